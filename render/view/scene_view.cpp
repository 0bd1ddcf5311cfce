// The scene view's orchestration: its construction (sampling the motion, framing the camera)
// and build(), which calls the member that draws each kind of item (body_view.cpp,
// frame_view.cpp, point_vector_view.cpp, arrow_view.cpp, trace_view.cpp, icr_view.cpp,
// grid_view.cpp, legend_view.cpp) and the dynamics and annotation views, in drawing order.

#include "render/view/scene_view.hpp"

#include <algorithm>

#include "render/view/annotations/annotation_view.hpp"
#include "render/view/dynamics_view.hpp"
#include "render/view/element_style.hpp"
#include "render/view/label_overrides_view.hpp"

namespace kinviz::render {

namespace {

// Drops a label that says what an earlier one at the same place says: a point E at the
// origin of frame E is named once, by the frame.
void removeRepeatedLabels(std::vector<Text>& texts) {
  const auto same = [](const Text& a, const Text& b) {
    if (a.screen_space || b.screen_space || a.spans.size() != b.spans.size()) return false;
    if (!((a.anchor - b.anchor).norm() <= 1e-5f * std::max(1.0f, a.anchor.norm()))) return false;
    for (std::size_t i = 0; i < a.spans.size(); ++i) {
      const TextSpan &p = a.spans[i], &q = b.spans[i];
      if (p.text != q.text || p.script != q.script || p.bold != q.bold || p.italic != q.italic)
        return false;
    }
    return true;
  };
  std::vector<Text> kept;
  kept.reserve(texts.size());
  for (Text& t : texts) {
    if (std::none_of(kept.begin(), kept.end(), [&](const Text& k) { return same(k, t); }))
      kept.push_back(std::move(t));
  }
  texts = std::move(kept);
}

}  // namespace

SceneView::SceneView(const kinviz::Scene& scene, const ViewOptions& options)
    : SceneView(scene, options, sampleMotion(scene, options)) {}

SceneView::SceneView(const kinviz::Scene& scene, const ViewOptions& options, MotionSamples motion)
    : scene_(scene), options_(options), motion_(std::move(motion)) {
  frameCamera();
}

void SceneView::setOptions(const ViewOptions& options) {
  options_ = options;
  frameCamera();
}

float SceneView::worldPerPixel() const {
  return camera_.worldPerPixel(camera_.target, options_.height);
}

DrawList SceneView::build(const Data& now, const std::vector<const Data*>& ghosts) const {
  return buildImpl(now, ghosts, !ghosts.empty(), false);
}

DrawList SceneView::buildFigure(const Data& now, const std::vector<const Data*>& ghosts) const {
  return buildImpl(now, ghosts, true, true);
}

DrawList SceneView::buildImpl(const Data& now, const std::vector<const Data*>& ghosts,
                              bool whole_span, bool still) const {
  const Palette& pal = palette(options_.theme);
  DrawList list;
  list.width = options_.width;
  list.height = options_.height;
  list.scale = options_.scale;
  list.camera = camera_;
  list.background = pal.background;
  list.transparent = options_.transparent;
  if (options_.layers.grid && scene_.show.grid) addGrid(list);
  const std::size_t grid_lines = list.polylines.size();
  const GhostStyle& ghost = scene_.styles.ghost;
  // A stroboscope's instants: labelled by their time or by the value of a coordinate.
  const auto instantLabel = [&](const Data& d) {
    return ghost.label_coordinate >= 0
               ? ghostValueLabel(ghost, d.q[std::size_t(ghost.label_coordinate)].v)
               : ghostTimeLabel(d.time);
  };
  if (options_.layers.bodies) {
    for (std::size_t g = 0; g < ghosts.size(); ++g) {
      const std::size_t before = list.meshes.size();
      addBodies(list, *ghosts[g], 0.12f + 0.33f * float(g + 1) / float(ghosts.size() + 1));
      if (ghost.time_labels)
        addGhostLabel(list, before, instantLabel(*ghosts[g]), pal.text, pal.halo);
    }
  }
  const std::size_t meshes_before_now = list.meshes.size();
  if (options_.layers.bodies) addBodies(list, now, 1.0f);
  if (options_.layers.bodies && !ghosts.empty() && ghost.time_labels)
    addGhostLabel(list, meshes_before_now, instantLabel(now), pal.text, pal.halo);
  if (options_.layers.traces) addTraces(list, now, whole_span);
  if (options_.layers.frames) addFrames(list, now);
  addPointsAndVectors(list, now);
  addArrows(list, now);
  if (options_.layers.dynamics)
    addDynamics(list, scene_, now, options_.theme == Theme::Dark,
                scene_.show.planar ? float(0.05 * motion_.characteristic) : 0.0f, torque_gaps_);
  addIcr(list, now);
  if (options_.layers.annotations) addAnnotations(list, scene_, now, motion_, pal);
  applyLabelOverrides(list, scene_.labels);
  removeRepeatedLabels(list.texts);
  if (options_.layers.legend) addLegend(list, grid_lines, still);
  if (!options_.layers.labels)
    list.texts.erase(std::remove_if(list.texts.begin(), list.texts.end(),
                                    [](const Text& x) { return !x.screen_space; }),
                     list.texts.end());
  return list;
}

}  // namespace kinviz::render
