// Loading a URDF robot (docs/urdf.md): the file read by tinyxml2 and urdfdom, turned into the
// scene layer's descriptions and built into a Scene, for each test robot of assets/robots/, and
// the UR5 in the ur5_urdf example scene (YAML with robot: and motions).
#include <benchmark/benchmark.h>

#include <string>

#include "kinematics/scene/scene.hpp"

namespace {

void BM_LoadUrdf(benchmark::State& state, const char* robot) {
  const std::string path = std::string(KINVIZ_SOURCE_DIR) + "/assets/robots/" + robot + ".urdf";
  for (auto _ : state) {
    const kinviz::Scene scene = kinviz::loadSceneFile(path);
    benchmark::DoNotOptimize(scene.model.nodes.size());
  }
}
BENCHMARK_CAPTURE(BM_LoadUrdf, ur5, "ur5")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadUrdf, diff_drive, "diff_drive")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadUrdf, gripper, "gripper")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadUrdf, stage, "stage")->Unit(benchmark::kMillisecond);

void BM_LoadUr5Scene(benchmark::State& state) {
  const std::string path = std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/ur5_urdf.yaml";
  for (auto _ : state) {
    const kinviz::Scene scene = kinviz::loadSceneFile(path);
    benchmark::DoNotOptimize(scene.model.nodes.size());
  }
}
BENCHMARK(BM_LoadUr5Scene)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
