// What traces cost: the motion samples (sampleMotion) of three examples with their traces
// refined (render/view/trace_refinement.cpp) and, for comparison, of the same scene without traces
// (the even sampling alone: bounds, centrodes, framing states); and one still figure's draw
// list, whose traces are cubic Hermite pieces cut into chords (render/view/trace_curve.cpp).
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/view/scene_view.hpp"

namespace {

const kinviz::Scene& scene(const std::string& name, bool traces) {
  static std::map<std::pair<std::string, bool>, kinviz::Scene> cache;
  auto it = cache.find({name, traces});
  if (it == cache.end()) {
    kinviz::Scene s =
        kinviz::loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
    if (!traces) s.show.traces.clear();
    it = cache.emplace(std::make_pair(name, traces), std::move(s)).first;
  }
  return it->second;
}

const char* const kNames[] = {"double_pendulum", "wheel_on_circle", "rolling_wheel"};

void BM_SampleMotion(benchmark::State& state) {
  const kinviz::Scene& s = scene(kNames[state.range(0)], state.range(1) != 0);
  kinviz::render::ViewOptions options;
  std::size_t samples = 0;
  for (auto _ : state) {
    const kinviz::render::MotionSamples m = kinviz::render::sampleMotion(s, options);
    samples = m.trace_times.size();
    benchmark::DoNotOptimize(m.bounds);
  }
  state.SetLabel(
      std::string(kNames[state.range(0)]) +
      (state.range(1) ? ", traced: " + std::to_string(samples) + " samples" : ", no traces"));
}
BENCHMARK(BM_SampleMotion)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);

void BM_BuildFigure(benchmark::State& state) {
  const kinviz::Scene& s = scene(kNames[state.range(0)], true);
  kinviz::render::ViewOptions options;
  options.width = 960;
  options.height = 600;
  kinviz::Data now(s.model);
  kinviz::evaluate(s.model, now, s.figure_times.back());
  kinviz::render::SceneView view(s, options);
  view.frameFor(now);
  std::size_t points = 0;
  for (auto _ : state) {
    const kinviz::render::DrawList list = view.buildFigure(now);
    points = 0;
    for (const auto& line : list.polylines) points += line.points.size();
    benchmark::DoNotOptimize(points);
  }
  state.SetLabel(std::string(kNames[state.range(0)]) + ", " + std::to_string(points) +
                 " polyline points");
}
BENCHMARK(BM_BuildFigure)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
