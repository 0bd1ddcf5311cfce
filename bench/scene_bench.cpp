// Scene-graph evaluation speed on the 6-DOF UR5-dimension arm of assets/scenes/spatial_arm.yaml:
// forward kinematics from given coordinates, the full evaluation with motion expressions, and
// the Jacobians; plus loop closure and mobile-base integration along a frame sequence.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace {

const kinviz::Scene& scene(const std::string& name) {
  static std::map<std::string, kinviz::Scene> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache
             .emplace(name, kinviz::loadSceneFile(std::string(KINVIZ_SOURCE_DIR) +
                                                  "/assets/scenes/" + name + ".yaml"))
             .first;
  return it->second;
}

int jointCount(const kinviz::Model& m) {
  int joints = 0;
  for (const kinviz::Node& n : m.nodes)
    if (n.joint != kinviz::AxisJoint::Fixed) ++joints;
  return joints;
}

// Poses, twists and accelerations of every frame from q, qd, qdd set in data.q.
void BM_ForwardKinematics(benchmark::State& state) {
  const kinviz::Model& m = scene("spatial_arm").model;
  kinviz::Data data(m);
  for (std::size_t i = 0; i < data.q.size(); ++i)
    data.q[i] = {0.3 + 0.2 * double(i), 0.5 - 0.1 * double(i), 0.2 * double(i) - 0.4};
  for (auto _ : state) {
    kinviz::forwardKinematics(m, data);
    benchmark::DoNotOptimize(data.nodes.back().I_a_N);
    benchmark::ClobberMemory();
  }
  const int joints = jointCount(m);
  state.counters["joints"] = joints;
  state.counters["nodes"] = double(m.nodes.size());
  state.counters["time_per_joint"] = benchmark::Counter(
      double(joints), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ForwardKinematics);

// evaluate(): the six motion expressions with their exact derivatives, then forward kinematics.
void BM_Evaluate(benchmark::State& state) {
  const kinviz::Model& m = scene("spatial_arm").model;
  kinviz::Data data(m);
  double t = 0.0;
  for (auto _ : state) {
    kinviz::evaluate(m, data, t);
    benchmark::DoNotOptimize(data.nodes.back().I_a_N);
    t += 1.0 / 30.0;
    if (t > m.end_time) t = 0.0;
  }
}
BENCHMARK(BM_Evaluate);

// Geometric Jacobian of the tool frame (6 x 6) and of the tool point (3 x 6).
void BM_FrameJacobian(benchmark::State& state) {
  const kinviz::Model& m = scene("spatial_arm").model;
  kinviz::Data data(m);
  kinviz::evaluate(m, data, 1.0);
  const int tool = m.frameIndex("tool");
  for (auto _ : state) {
    auto J = kinviz::frameJacobian(m, data, tool);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_FrameJacobian);

void BM_PointJacobian(benchmark::State& state) {
  const kinviz::Model& m = scene("spatial_arm").model;
  kinviz::Data data(m);
  kinviz::evaluate(m, data, 1.0);
  const int tool = m.frameIndex("tool");
  const Eigen::Vector3d p(0.01, 0.02, 0.03);
  for (auto _ : state) {
    auto J = kinviz::pointJacobian(m, data, tool, p);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_PointJacobian);

// One frame of a render at 30 frames/s, in order: continuation of the four-bar's loop closure
// or RK4 of the differential drive from the previous frame's cache.
void BM_FrameSequence(benchmark::State& state, const char* name) {
  const kinviz::Scene& s = scene(name);
  const kinviz::Model& m = s.model;
  kinviz::Data data(m);
  int frame = 0;
  for (auto _ : state) {
    const double t = m.start_time + double(frame) / s.fps;
    kinviz::evaluate(m, data, t);
    benchmark::DoNotOptimize(data.nodes.back().I_r_ON);
    if (t + 1.0 / s.fps > m.end_time) {
      frame = 0;
      state.PauseTiming();
      data = kinviz::Data(m);
      state.ResumeTiming();
    } else {
      ++frame;
    }
  }
}
BENCHMARK_CAPTURE(BM_FrameSequence, four_bar, "four_bar");
BENCHMARK_CAPTURE(BM_FrameSequence, diff_drive, "diff_drive");

}  // namespace

BENCHMARK_MAIN();
