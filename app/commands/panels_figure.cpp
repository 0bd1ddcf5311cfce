#include "app/commands/panels_figure.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene_description.hpp"
#include "render/draw_list/draw_list_merge.hpp"
#include "render/finish/picture.hpp"
#include "render/framing/crop.hpp"
#include "render/view/element_style.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz {

namespace {

// The grid of the panels in a width x height output at `scale`.
render::GridRequest gridRequest(const ScenePanels& p, int width, int height, float scale) {
  render::GridRequest r;
  r.count = int(p.panels.size());
  r.columns = p.columns;
  r.width = width;
  r.height = height;
  r.scale = scale;
  r.title = !p.title.empty();
  r.captions = std::any_of(p.panels.begin(), p.panels.end(), [](const ScenePanel& q) {
    return !q.caption.empty() || q.time_caption.has_value();
  });
  std::vector<std::string> labels;
  bool arrows = false;
  for (const ScenePanel& q : p.panels) {
    if (!q.arrow) continue;
    arrows = true;
    labels.push_back(*q.arrow);
  }
  if (arrows) r.gap_px = render::arrowGapPx(labels, scale);
  // An arrow into the first panel of a row comes from the row above: room before every row.
  const int columns = r.columns > 0 ? std::min(r.columns, r.count) : r.count;
  for (std::size_t k = 0; k < p.panels.size(); ++k)
    if (p.panels[k].arrow && k % std::size_t(columns) == 0) r.lead_gap = true;
  return r;
}

// Leaves out the labels of a ghost frame that say nothing the panel does not say already: its
// name when its origin is the origin of a frame the panel shows (an Euler sequence: the axis
// labels tell the frames apart, as the scene view does for frames sharing an origin in one
// picture). The letter of an axis the rotation kept stays: it lies under the panel's own axis,
// and the finishing pass writes the two as one label, "x_B′ = x_B″" after a turn about x′
// (label_join.hpp). A frame's name is anchored at the tail of the axis it names.
void dropRepeatedGhostLabels(render::DrawList& ghost, const render::DrawList& panel) {
  std::vector<const render::Arrow*> axes;
  for (const render::Arrow& a : panel.arrows)
    if (a.quantity == render::Quantity::FrameAxis) axes.push_back(&a);
  const auto repeated = [&](const render::Text& t) {
    if (t.names.kind != render::ItemKind::Arrow) return false;
    const render::Arrow& g = ghost.arrows.at(std::size_t(t.names.index));
    if (g.quantity != render::Quantity::FrameAxis) return false;
    const float near = 1e-5f * std::max(1.0f, (g.head - g.tail).norm());
    if (t.anchor != g.tail) return false;  // an axis letter
    return std::any_of(axes.begin(), axes.end(),
                       [&](const render::Arrow* a) { return (a->tail - g.tail).norm() <= near; });
  };
  ghost.texts.erase(std::remove_if(ghost.texts.begin(), ghost.texts.end(), repeated),
                    ghost.texts.end());
}

bool* layer(render::Layers& layers, const std::string& name) {
  for (const render::LayerInfo& l : render::layerTable())
    if (name == l.name) return &(layers.*l.member);
  return nullptr;
}

}  // namespace

std::pair<int, int> scenePanelsSize(const Scene& scene, float scale) {
  const render::GridRequest r = gridRequest(scene.panels, 0, 0, scale);
  return render::gridSize(r, int(std::lround(kPanelWidthPx * scale)),
                          int(std::lround(kPanelHeightPx * scale)));
}

std::pair<int, int> fittedPanelsSize(const Scene& scene, const render::ViewOptions& view) {
  const float s = view.scale;
  render::ViewOptions v = view;
  std::tie(v.width, v.height) = scenePanelsSize(scene, s);
  if (v.width > kMaxFittedSidePx || v.height > kMaxFittedSidePx) return {v.width, v.height};
  const render::Composition c = scenePanelsComposition(scene, v);
  float top = 1e30f, bottom = -1e30f;
  for (const render::CompositionPanel& p : c.panels)
    if (const auto box = render::contentBox(p.list)) {
      top = std::min(top, box->y0);
      bottom = std::max(bottom, box->y1);
    }
  const int full = int(std::lround(kPanelHeightPx * s));
  if (!(bottom > top)) return {v.width, v.height};
  // The content's extent plus a margin above and below (the framing centres it); the full
  // height stays when the fit would save less than a tenth of it.
  const float margin = kFittedMarginPx * s;
  const int needed = int(std::ceil(bottom - top + 2 * margin));
  if (float(needed) > 0.9f * float(full)) return {v.width, v.height};
  const render::GridRequest r = gridRequest(scene.panels, 0, 0, s);
  return render::gridSize(r, int(std::lround(kPanelWidthPx * s)),
                          std::max(needed, int(std::lround(kMinFittedHeightPx * s))));
}

render::Composition scenePanelsComposition(const Scene& scene, const render::ViewOptions& view) {
  const ScenePanels& p = scene.panels;
  const float s = view.scale;
  const render::GridRequest request = gridRequest(p, view.width, view.height, s);
  const render::GridLayout grid = render::panelGrid(request);
  const render::Palette& pal = render::palette(view.theme);

  // One framing for every panel: the scene with every triad any panel shows.
  Scene framing = scene;
  std::set<int> all(scene.show.frames.begin(), scene.show.frames.end());
  for (const ScenePanel& q : p.panels) {
    if (q.frames) all.insert(q.frames->begin(), q.frames->end());
    all.insert(q.ghosts.begin(), q.ghosts.end());
  }
  framing.show.frames.assign(all.begin(), all.end());
  for (const ScenePanel& q : p.panels)
    framing.annotations.insert(framing.annotations.end(), q.annotations.begin(),
                               q.annotations.end());

  render::Composition c;
  c.width = view.width;
  c.height = view.height;
  c.scale = s;
  c.background = pal.background;
  c.transparent = view.transparent;
  c.overlay = render::overlayList(view.width, view.height, s);
  render::CompositionOverlay overlay(c.overlay);
  Data data(scene.model);
  for (std::size_t k = 0; k < p.panels.size(); ++k) {
    const ScenePanel& q = p.panels[k];
    const render::PanelRect& rect = grid.panels[k];
    render::ViewOptions v = view;
    v.width = rect.w;
    v.height = rect.h;
    v.layers.legend = false;  // a legend per panel would repeat itself
    for (const auto& [name, at] : q.hide) {
      bool* flag = layer(v.layers, name);
      if (!flag) {
        std::vector<std::string> names;
        std::string list;
        for (const render::LayerInfo& l : render::layerTable()) {
          names.emplace_back(l.name);
          list += (list.empty() ? "" : ", ") + std::string(l.name);
        }
        throw SceneError(scene.source, at.line, at.column,
                         "panel hide: unknown layer '" + excerpt(name) + "'" +
                             didYouMean(name, names) + ", expected one of: " + list);
      }
      *flag = false;
    }
    // The camera of the whole figure, with this panel's orbit.
    Scene framed = framing;
    if (q.azimuth_deg) framed.camera.azimuth_deg = *q.azimuth_deg;
    if (q.elevation_deg) framed.camera.elevation_deg = *q.elevation_deg;
    v.camera = render::SceneView(framed, v).camera();

    Scene shown = scene;
    if (q.frames) shown.show.frames = *q.frames;
    shown.annotations.insert(shown.annotations.end(), q.annotations.begin(), q.annotations.end());
    evaluate(scene.model, data, q.time);
    render::DrawList list = render::SceneView(shown, v).buildFigure(data);
    if (!q.ghosts.empty()) {
      // The ghost triads alone (with their labels), faded, under the panel's picture.
      Scene ghost = scene;
      ghost.show.frames = q.ghosts;
      render::ViewOptions g = v;
      for (const render::LayerInfo& l : render::layerTable()) g.layers.*l.member = false;
      g.layers.frames = true;
      g.layers.labels = v.layers.labels;
      render::DrawList under = render::SceneView(ghost, g).buildFigure(data);
      dropRepeatedGhostLabels(under, list);
      render::fade(under, kGhostOpacity);
      render::mergeUnder(list, std::move(under));
    }
    render::finishPicture(list);
    c.panels.push_back({rect, std::move(list)});

    if (q.time_caption)
      overlay.text(render::ghostTimeLabel(q.time, *q.time_caption), grid.captions[k],
                   render::kCaptionPx, render::Align::Center, pal.text);
    else if (!q.caption.empty())
      overlay.text(q.caption, grid.captions[k], render::kCaptionPx, render::Align::Center,
                   pal.text);
    if (q.arrow && k > 0) {
      Eigen::Vector2f tail, head, label;
      render::arrowBetween(grid.panels[k - 1], rect, std::max(request.gap_px, 16.0f * s), s, tail,
                           head, label);
      overlay.arrow(tail, head, pal.text, 2.5f, 14.0f);
      if (!q.arrow->empty())
        overlay.text(*q.arrow, label, render::kArrowLabelPx, render::Align::Center, pal.text);
    }
  }
  if (!p.title.empty())
    overlay.text(p.title, {0.5f * float(view.width), grid.title_baseline}, render::kTitlePx,
                 render::Align::Center, pal.text, true);
  render::finishComposition(c);
  return c;
}

}  // namespace kinviz
