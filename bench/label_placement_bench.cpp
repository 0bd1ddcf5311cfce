// What placing the labels costs (render/finish/labels/label_placement.cpp): a planar chain of N
// links (4 to 64), each with the velocity of its tip labelled (N labels), at 960x600. Measured:
//   BM_PlaceLabels/N/still   the placement step alone (the picture's ink, its map and the choice
//                            of every label's spot) of a still figure
//   BM_PlaceLabels/N/frame   the same for an animation frame, each label with its previous spot
//   BM_FinishStill/N         the whole finishing pass of the still (projection, text layout,
//                            placement, leader lines, label surfaces)
//   BM_FinishFrame/N         the whole finishing pass of an animation frame with a LabelHistory
#include <benchmark/benchmark.h>

#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/finish/labels/label_ink.hpp"
#include "render/finish/labels/label_placement.hpp"
#include "render/finish/picture.hpp"
#include "render/view/scene_view.hpp"

namespace {

using namespace kinviz;

// A chain of n links of length 1 curled into most of a circle, turning about its base (its
// velocities from 0 at the base to the tip's), each joint's bend swinging a little out of phase.
std::string chainScene(int n) {
  const std::string bend = std::to_string(0.6 * 2.0 * 3.14159265 / n);
  std::string yaml = "name: chain\ntime: {start: 0, end: 2, fps: 30, figure: 0.6}\nframes:\n";
  for (int k = 1; k <= n; ++k) {
    const std::string motion =
        k == 1 ? "0.5*t" : bend + " + 0.1*sin(t + " + std::to_string(0.7 * k) + ")";
    yaml +=
        "  - {name: L" + std::to_string(k) +
        (k > 1 ? ", parent: L" + std::to_string(k - 1) + ", position: [1, 0, 0]" : std::string()) +
        ", joint: {type: revolute, axis: z, coordinate: q" + std::to_string(k) + ", motion: \"" +
        motion + "\"}}\n";
  }
  yaml += "points:\n";
  for (int k = 1; k <= n; ++k)
    yaml += "  - {name: P" + std::to_string(k) + ", frame: L" + std::to_string(k) +
            ", position: [1, 0, 0]}\n";
  yaml += "bodies:\n";
  for (int k = 1; k <= n; ++k)
    yaml += "  - {frame: L" + std::to_string(k) + ", shape: link, to: [1, 0, 0], width: 0.06}\n";
  yaml += "show:\n  frames: []\n  grid: false\n  velocity: [";
  for (int k = 1; k <= n; ++k) yaml += (k > 1 ? ", P" : "P") + std::to_string(k);
  yaml += "]\n  scale: {velocity: 0.5}\n";
  return yaml;
}

struct Chain {
  Scene scene;
  render::ViewOptions options;
  explicit Chain(int n) : scene(parseScene(chainScene(n), "chain.yaml")) {
    options.width = 960;
    options.height = 600;
  }
  // The frame at time t, built (not finished).
  render::DrawList frame(double t) const {
    Data now(scene.model);
    evaluate(scene.model, now, t);
    return render::SceneView(scene, options).build(now);
  }
};

// The placement's input of a finished list, as the finishing pass makes it: every label's box at
// its preferred spot (its ink less its shift, with the halo margin), what it names, where.
std::vector<render::LabelBox> labelBoxes(const render::DrawList& list, bool with_previous) {
  std::vector<render::LabelBox> boxes;
  for (const render::FinishedLabel& l : list.finished.labels) {
    render::LabelBox b;
    b.margin = l.halo_px + list.scale;
    b.box = {l.ink.x0 - l.shift.x() - b.margin, l.ink.y0 - l.shift.y() - b.margin,
             l.ink.x1 - l.shift.x() + b.margin, l.ink.y1 - l.shift.y() + b.margin};
    b.movable = !l.screen_space;
    if (b.movable) {
      b.items.push_back(l.names);
      if (l.names.kind == render::ItemKind::Arrow) {
        const render::ScreenArrow& a = list.finished.arrows[std::size_t(l.names.index)];
        b.anchors.push_back({a.tip, a.head_half_width});
      }
      if (with_previous) b.previous = l.shift;
    }
    boxes.push_back(b);
  }
  return boxes;
}

void placeOnce(const render::DrawList& list, const std::vector<render::LabelBox>& boxes,
               bool still) {
  const render::Projector p(list);
  const std::vector<render::InkPiece> ink = render::pictureInk(list, p);
  render::PlacementOptions o;
  o.still = still;
  const auto spots = render::placeLabels(boxes, {&ink, list.width, list.height, list.scale}, o);
  benchmark::DoNotOptimize(spots.data());
}

void BM_PlaceLabels(benchmark::State& state) {
  const Chain chain(int(state.range(0)));
  const bool still = state.range(1) == 0;
  render::DrawList list = chain.frame(0.6);
  render::finishPicture(list);
  const std::vector<render::LabelBox> boxes = labelBoxes(list, !still);
  for (auto _ : state) placeOnce(list, boxes, still);
  state.SetLabel(std::to_string(boxes.size()) + " labels, " + (still ? "still" : "frame"));
}
BENCHMARK(BM_PlaceLabels)->ArgsProduct({{4, 8, 16, 32, 64}, {0, 1}})->Unit(benchmark::kMillisecond);

void BM_FinishStill(benchmark::State& state) {
  const Chain chain(int(state.range(0)));
  const render::DrawList list = chain.frame(0.6);
  for (auto _ : state) {
    render::DrawList copy = list;
    render::finishPicture(copy);
    benchmark::DoNotOptimize(copy.finished.labels.data());
  }
}
BENCHMARK(BM_FinishStill)->RangeMultiplier(2)->Range(4, 64)->Unit(benchmark::kMillisecond);

void BM_FinishFrame(benchmark::State& state) {
  const Chain chain(int(state.range(0)));
  // The history of the frames before, as in a render.
  render::LabelHistory history;
  for (int k = 0; k < 18; ++k) {
    render::DrawList before = chain.frame(double(k) / 30.0);
    render::finishPicture(before, &history);
  }
  const render::DrawList list = chain.frame(0.6);
  for (auto _ : state) {
    render::DrawList copy = list;
    render::LabelHistory h = history;
    render::finishPicture(copy, &h);
    benchmark::DoNotOptimize(copy.finished.labels.data());
  }
}
BENCHMARK(BM_FinishFrame)->RangeMultiplier(2)->Range(4, 64)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
