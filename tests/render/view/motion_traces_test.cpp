// The drawn traces follow the exact paths at print resolution: in the figure of double_pendulum
// (the last 1.5 s of two chaotic paths) and of a fast wheel rolling on a circle (a rim point's
// epicycloid traced sixteen times, checked against its closed form), the drawn polyline stays
// within kBoundPx of the path evaluated independently at dense times, both ways (every path
// point near the polyline, every polyline vertex near the path). Chords through the even
// samples alone (the drawing without refinement and Hermite pieces) are measured too: they are
// far off, so this test fails without refinement and Hermite pieces.
#include "render/view/motion_traces.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {
namespace {

constexpr float kBoundPx = 0.5f;

float toSegment(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  const Eigen::Vector2f d = b - a;
  const float l2 = d.squaredNorm();
  const float s = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0f, 1.0f) : 0.0f;
  return (a + s * d - p).norm();
}

// Largest distance from each point of the polyline `from` to the polyline `to` (up to kCell:
// farther is reported as kCell), through a grid of kCell-pixel cells holding the segments that
// touch them.
constexpr float kCell = 32.0f;
float farthest(const std::vector<Eigen::Vector2f>& from, const std::vector<Eigen::Vector2f>& to) {
  std::map<std::pair<int, int>, std::vector<std::size_t>> grid;
  const auto cell = [](float x) { return int(std::floor(x / kCell)); };
  for (std::size_t k = 0; k + 1 < to.size(); ++k)
    for (int x = cell(std::min(to[k].x(), to[k + 1].x()));
         x <= cell(std::max(to[k].x(), to[k + 1].x())); ++x)
      for (int y = cell(std::min(to[k].y(), to[k + 1].y()));
           y <= cell(std::max(to[k].y(), to[k + 1].y())); ++y)
        grid[{x, y}].push_back(k);
  // Every point of `from`, its chords walked in steps of at most a pixel.
  std::vector<Eigen::Vector2f> walked;
  for (std::size_t k = 0; k + 1 < from.size(); ++k) {
    const int steps = std::max(1, int(std::ceil((from[k + 1] - from[k]).norm())));
    for (int j = 0; j < steps; ++j)
      walked.push_back(from[k] + (from[k + 1] - from[k]) * (float(j) / float(steps)));
  }
  if (!from.empty()) walked.push_back(from.back());
  float worst = 0;
  for (const auto& p : walked) {
    float best = kCell;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const auto it = grid.find({cell(p.x()) + dx, cell(p.y()) + dy});
        if (it == grid.end()) continue;
        for (const std::size_t k : it->second)
          best = std::min(best, toSegment(p, to[k], to[k + 1]));
      }
    worst = std::max(worst, best);
  }
  return worst;
}

float hausdorff(const std::vector<Eigen::Vector2f>& a, const std::vector<Eigen::Vector2f>& b) {
  return std::max(farthest(a, b), farthest(b, a));
}

struct Measured {
  float drawn_px = 0, even_chords_px = 0;
  std::size_t drawn_points = 0, samples = 0;
};

// The figure of `scene` at its figure time, 960x600, light theme; `exact(t)` is trace 0's
// position at t, evaluated without the motion samples.
Measured measure(const Scene& scene, const std::function<Eigen::Vector3d(double)>& exact) {
  ViewOptions options;
  options.width = 960;
  options.height = 600;
  const double t = scene.figure_times.back();
  Data now(scene.model);
  evaluate(scene.model, now, t);
  SceneView full(scene, options);
  full.frameFor(now);
  // The same camera, the traces alone.
  ViewOptions alone = options;
  alone.camera = full.camera();
  alone.layers = Layers{};
  for (const LayerInfo& layer : layerTable()) alone.layers.*layer.member = false;
  alone.layers.traces = true;
  const SceneView view(scene, alone, full.motion());
  const DrawList list = view.buildFigure(now);
  EXPECT_FALSE(list.polylines.empty());
  if (list.polylines.empty()) return {};
  const Camera& camera = view.camera();
  const auto px = [&](const Eigen::Vector3d& w) {
    return camera.project(w.cast<float>(), options.width, options.height).head<2>().eval();
  };
  std::vector<Eigen::Vector2f> drawn;
  for (const auto& p : list.polylines.front().points) drawn.push_back(px(p.cast<double>()));
  // The time span the first trace covers in this figure (a tail, or the whole span).
  const ElementStyle* style = nullptr;
  if (const auto it = scene.styles.traces.find(scene.show.traces.front());
      it != scene.styles.traces.end())
    style = &it->second;
  const double from = style && style->tail_s ? t - double(*style->tail_s) : scene.model.start_time;
  const double to = style && style->tail_s ? t : scene.model.end_time;
  // The path at dense times (a few tenths of a pixel apart), once.
  std::vector<std::pair<double, Eigen::Vector2f>> dense;
  for (int k = 0; k <= 6000; ++k) {
    const double s = from + (to - from) * k / 6000;
    dense.emplace_back(s, px(exact(s)));
  }
  const auto pathOver = [&](double a, double b) {
    std::vector<Eigen::Vector2f> path;
    for (const auto& [s, p] : dense)
      if (s >= a - 1e-12 && s <= b + 1e-12) path.push_back(p);
    if (a > from) path.insert(path.begin(), px(exact(a)));
    return path;
  };
  // The drawing without refinement: chords through the even samples in the span, ending at the
  // point now.
  std::vector<Eigen::Vector2f> even;
  const MotionSamples& motion = view.motion();
  double first = to;
  for (const double s : motion.times)
    if (s >= from - 1e-12 && s <= to + 1e-12) {
      first = std::min(first, s);
      even.push_back(px(exact(s)));
    }
  even.push_back(px(exact(to)));
  Measured m;
  m.drawn_px = hausdorff(drawn, pathOver(from, to));
  m.even_chords_px = hausdorff(even, pathOver(first, to));
  m.drawn_points = drawn.size();
  m.samples = motion.trace_times.size();
  return m;
}

TEST(MotionTraces, DoublePendulumTraceWithinBoundOfThePath) {
  const Scene scene =
      loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/double_pendulum.yaml");
  Data data(scene.model);
  const int q = scene.show.traces.front();
  const Measured m = measure(scene, [&](double t) {
    evaluate(scene.model, data, t);
    return pointState(scene.model, data, q).I_r_OP;
  });
  std::printf(
      "double_pendulum: drawn %.3f px off the path (%zu points, %zu samples), chords "
      "through the even samples %.2f px\n",
      m.drawn_px, m.drawn_points, m.samples, m.even_chords_px);
  EXPECT_LT(m.drawn_px, kBoundPx);
  EXPECT_GT(m.even_chords_px, 4 * kBoundPx);  // what the test would see without refinement
}

TEST(MotionTraces, FastWheelOnCircleTraceWithinBoundOfItsEpicycloid) {
  // Sixteen times the example's speed: the rim point P goes round the nephroid sixteen times.
  const Scene scene = loadSceneFile(
      std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/wheel_on_circle.yaml", {{"w", "16*pi"}});
  const double R = 0.8, r = 0.4, w = 16 * M_PI;
  const auto epicycloid = [&](double t) {
    const double phi = w * t, psi = r / (R + r) * phi;
    return Eigen::Vector3d((R + r) * std::cos(psi) - r * std::cos(phi),
                           (R + r) * std::sin(psi) - r * std::sin(phi), 0.0);
  };
  // The closed form is the model's rim point (the model is checked, not assumed).
  Data data(scene.model);
  for (const double t : {0.0, 0.37, 2.9}) {
    evaluate(scene.model, data, t);
    EXPECT_LT((pointState(scene.model, data, scene.show.traces.front()).I_r_OP - epicycloid(t))
                  .head<2>()
                  .norm(),
              1e-9)
        << t;
  }
  const Measured m = measure(scene, epicycloid);
  std::printf(
      "wheel_on_circle at w = 16 pi: drawn %.3f px off the epicycloid (%zu points, %zu "
      "samples), chords through the even samples %.2f px\n",
      m.drawn_px, m.drawn_points, m.samples, m.even_chords_px);
  EXPECT_LT(m.drawn_px, kBoundPx);
  EXPECT_GT(m.even_chords_px, 4 * kBoundPx);
}

}  // namespace
}  // namespace kinviz::render
