// GL rendering of a representative lecture frame (two-link arm: 2 link bars, 3 frames with
// triads, 4 vector arrows, a 200-point trajectory, 6 labels, a grid) at 1920x1080 with 4x MSAA.
// Time per iteration = render() (draw + resolve + read-back); counters draw_ms and readback_ms
// split it. Arguments: backend (0 OSMesa, 1 EGL), samples.

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <tuple>

#include "render/backends/gl/gl_renderer.hpp"

namespace {

using namespace kinviz::render;

void addTriad(DrawList& list, const Eigen::Vector3f& I_r_OB, float angle, const char* name) {
  const Eigen::Matrix3f R_IB = Eigen::AngleAxisf(angle, Eigen::Vector3f::UnitZ()).matrix();
  const Color colors[3] = {{0.8f, 0.1f, 0.1f, 1}, {0.1f, 0.6f, 0.1f, 1}, {0.1f, 0.2f, 0.8f, 1}};
  for (int k = 0; k < 3; ++k) {
    Arrow a;
    a.tail = I_r_OB;
    a.head = I_r_OB + 0.35f * R_IB.col(k);
    a.color = colors[k];
    a.quantity = Quantity::FrameAxis;
    a.width_px = 2;
    a.head_px = 10;
    list.arrows.push_back(a);
  }
  Text label;
  label.anchor = I_r_OB;
  label.offset_px = {-18, 18};
  label.spans = {{"{"}, {name}, {"}"}};
  label.size_px = 18;
  list.texts.push_back(label);
}

DrawList twoLinkArm() {
  DrawList list;
  list.width = 1920;
  list.height = 1080;
  list.camera.projection = Projection::Perspective;
  list.camera.eye = {0.6f, -1.2f, 4.5f};
  list.camera.target = {0.6f, 0.4f, 0};
  list.camera.up = {0, 1, 0};

  Polyline grid;
  grid.color = {0.88f, 0.88f, 0.88f, 1};
  grid.width_px = 1;
  for (int i = -10; i <= 10; ++i) {
    grid.points = {{0.2f * i, -2, 0}, {0.2f * i, 2, 0}};
    list.polylines.push_back(grid);
    grid.points = {{-2, 0.2f * i, 0}, {2, 0.2f * i, 0}};
    list.polylines.push_back(grid);
  }

  const float q1 = 0.5f, q2 = 0.7f, l1 = 1.0f, l2 = 0.8f;
  const Eigen::Vector3f I_r_OA{0, 0, 0};
  const Eigen::Vector3f I_r_OB = I_r_OA + l1 * Eigen::Vector3f(std::cos(q1), std::sin(q1), 0);
  const Eigen::Vector3f I_r_OC =
      I_r_OB + l2 * Eigen::Vector3f(std::cos(q1 + q2), std::sin(q1 + q2), 0);
  for (const auto& [from, to, angle] :
       {std::tuple{I_r_OA, I_r_OB, q1}, {I_r_OB, I_r_OC, q1 + q2}}) {
    Mesh link;
    link.size = {(to - from).norm(), 0.08f, 0.05f};
    link.pose = Eigen::Translation3f(0.5f * (from + to)) *
                Eigen::AngleAxisf(angle, Eigen::Vector3f::UnitZ());
    link.color = {0.35f, 0.55f, 0.85f, 1};
    list.meshes.push_back(link);
    Mesh joint;
    joint.shape = Shape::Cylinder;
    joint.size = {0.06f, 0.06f, 0.1f};
    joint.pose = Eigen::Isometry3f(Eigen::Translation3f(from));
    joint.color = {0.9f, 0.9f, 0.9f, 1};
    list.meshes.push_back(joint);
  }
  addTriad(list, I_r_OA, 0, "I");
  addTriad(list, I_r_OB, q1, "A");
  addTriad(list, I_r_OC, q1 + q2, "B");

  const Color vcol{0.85f, 0.15f, 0.15f, 1};
  const Eigen::Vector3f arrows[4][2] = {{I_r_OB, I_r_OB + Eigen::Vector3f(-0.3f, 0.5f, 0)},
                                        {I_r_OC, I_r_OC + Eigen::Vector3f(-0.7f, 0.3f, 0)},
                                        {I_r_OA, I_r_OA + Eigen::Vector3f(0, 0, 0.6f)},
                                        {I_r_OB, I_r_OB + Eigen::Vector3f(0, 0, 0.9f)}};
  for (int i = 0; i < 4; ++i) {
    Arrow a;
    a.tail = arrows[i][0];
    a.head = arrows[i][1];
    a.color = vcol;
    a.width_px = 3;
    a.head_px = 16;
    a.double_head = i >= 2;
    list.arrows.push_back(a);
  }
  Polyline trajectory;
  for (int i = 0; i < 200; ++i) {
    const float t = float(i) / 199.0f * 6.0f;
    const float a = q1 + 0.3f * std::sin(t), b = a + q2 + 0.4f * std::sin(1.3f * t);
    trajectory.points.push_back(
        {l1 * std::cos(a) + l2 * std::cos(b), l1 * std::sin(a) + l2 * std::sin(b), 0});
  }
  trajectory.color = {0.9f, 0.45f, 0.1f, 1};
  trajectory.width_px = 3;
  trajectory.fade = true;
  trajectory.on_top = true;
  list.polylines.push_back(trajectory);

  Text v1;
  v1.anchor = arrows[0][1];
  v1.spans = {{"v", Script::Normal, true}, {"B", Script::Subscript}};
  list.texts.push_back(v1);
  Text v2 = v1;
  v2.anchor = arrows[1][1];
  v2.spans = {{"v", Script::Normal, true}, {"C", Script::Subscript}};
  list.texts.push_back(v2);
  Text phi;
  phi.screen_space = true;
  phi.anchor = {40, 60, 0};
  phi.spans = {{"\xcf\x86\xcc\x87", Script::Normal}, {"1", Script::Subscript}, {" = 0.5 rad/s"}};
  phi.size_px = 24;
  list.texts.push_back(phi);
  return list;
}

void BM_Render(benchmark::State& state) {
  const GlBackend backend = state.range(0) == 0 ? GlBackend::OSMesa : GlBackend::Egl;
  GlRenderer renderer(RendererOptions{backend, int(state.range(1))});
  const DrawList list = twoLinkArm();
  Image image;
  renderer.render(list, image);  // warm-up: framebuffers, glyph atlas
  double draw = 0, readback = 0;
  for (auto _ : state) {
    renderer.render(list, image);
    benchmark::DoNotOptimize(image.rgba.data());
    draw += renderer.lastTimings().draw_ms;
    readback += renderer.lastTimings().readback_ms;
  }
  state.counters["draw_ms"] = benchmark::Counter(draw, benchmark::Counter::kAvgIterations);
  state.counters["readback_ms"] = benchmark::Counter(readback, benchmark::Counter::kAvgIterations);
  state.SetLabel(renderer.description());
}
BENCHMARK(BM_Render)
    ->ArgNames({"egl", "samples"})
    ->Args({0, 4})
    ->Args({1, 4})
    ->Args({0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
