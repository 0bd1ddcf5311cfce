// Speed of `kinviz eval --times ... --csv|--json` on the six-joint arm of
// assets/scenes/spatial_arm.yaml: evaluating every quantity of an instant (QuantitySet), and
// evaluating plus writing a CSV row or a JSON line, reported as instants per second.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "app/eval/quantities.hpp"
#include "kinematics/scene/scene.hpp"

namespace {

const kinviz::Scene& arm() {
  static const kinviz::Scene scene =
      kinviz::loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/spatial_arm.yaml");
  return scene;
}

enum Output { None, Csv, Json };

void run(benchmark::State& state, Output output) {
  kinviz::QuantitySet q(arm());
  std::vector<double> values;
  std::string buffer;
  double t = 0.0;
  for (auto _ : state) {
    q.evaluate(t, values);
    if (output == Csv) q.appendCsvRow(buffer, values);
    if (output == Json) q.appendJson(buffer, values, false);
    if (buffer.size() > (1u << 20)) buffer.clear();
    benchmark::DoNotOptimize(buffer.data());
    t += 1e-4;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["columns"] = double(q.columns().size());
}

void BM_EvaluateQuantities(benchmark::State& state) {
  run(state, None);
}
void BM_CsvRow(benchmark::State& state) {
  run(state, Csv);
}
void BM_JsonLine(benchmark::State& state) {
  run(state, Json);
}

BENCHMARK(BM_EvaluateQuantities);
BENCHMARK(BM_CsvRow);
BENCHMARK(BM_JsonLine);

}  // namespace

BENCHMARK_MAIN();
