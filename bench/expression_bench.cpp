// Cost of evaluating motion expressions and keyframe tracks (value and two exact derivatives),
// and of compiling an expression.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "kinematics/motion/expression.hpp"
#include "kinematics/motion/keyframes.hpp"

namespace kinviz {
namespace {

constexpr const char* kShort = "pi/4 + 0.5*sin(2*t)";
constexpr const char* kLong =
    "a1*cos(w*t)^2 + exp(-0.3*t)*sin(3*t + phi) - sqrt(1 + t^2)/(2 + cos(t)) + "
    "atan2(sin(t), cos(t) + 2) + max(t, 1)*log(2 + t*t)";

const ParameterMap& parameters() {
  static const ParameterMap p{{"a1", 0.7}, {"w", 2.5}, {"phi", 0.3}};
  return p;
}

void evaluateExpression(benchmark::State& state, const char* text) {
  const Expression e = Expression::parse(text, parameters());
  double t = 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.evaluate(t));
    t += 1e-3;
  }
  state.counters["instructions"] = static_cast<double>(e.instructionCount());
}

void BM_EvaluateShort(benchmark::State& state) {
  evaluateExpression(state, kShort);
}
void BM_EvaluateLong(benchmark::State& state) {
  evaluateExpression(state, kLong);
}

// The same short expression written directly with Jet operations: the floor for the interpreter.
void BM_HandWrittenJetShort(benchmark::State& state) {
  double t = 0.1;
  for (auto _ : state) {
    const Jet j = Jet::constant(std::numbers::pi / 4) + 0.5 * sin(2.0 * Jet::variable(t));
    benchmark::DoNotOptimize(j);
    t += 1e-3;
  }
}

void BM_EvaluateCheckedLong(benchmark::State& state) {
  const Expression e = Expression::parse(kLong, parameters());
  double t = 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.evaluateChecked(t));
    t += 1e-3;
  }
}

void BM_ParseLong(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(Expression::parse(kLong, parameters()));
}

// A keyframe track with state.range(0) keys, evaluated at times sweeping through it.
void evaluateTrack(benchmark::State& state, Interpolation interpolation) {
  const auto n = static_cast<int>(state.range(0));
  std::vector<double> times, values;
  for (int k = 0; k < n; ++k) {
    times.push_back(0.5 * k + 0.1 * std::sin(k));
    values.push_back(std::cos(0.7 * k));
  }
  const Keyframes track(times, values, interpolation);
  const double span = track.endTime() - track.startTime();
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(track.evaluate(t));
    t += 0.0137;
    if (t > span) t -= span;
  }
}

void BM_KeyframesCubic(benchmark::State& state) {
  evaluateTrack(state, Interpolation::Cubic);
}
void BM_KeyframesQuintic(benchmark::State& state) {
  evaluateTrack(state, Interpolation::Quintic);
}

void BM_BuildQuintic(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  std::vector<double> times, values;
  for (int k = 0; k < n; ++k) {
    times.push_back(0.5 * k);
    values.push_back(std::cos(0.7 * k));
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(Keyframes(times, values, Interpolation::Quintic));
  }
}

BENCHMARK(BM_EvaluateShort);
BENCHMARK(BM_HandWrittenJetShort);
BENCHMARK(BM_EvaluateLong);
BENCHMARK(BM_EvaluateCheckedLong);
BENCHMARK(BM_ParseLong);
BENCHMARK(BM_KeyframesCubic)->Arg(8)->Arg(1000);
BENCHMARK(BM_KeyframesQuintic)->Arg(8)->Arg(1000);
BENCHMARK(BM_BuildQuintic)->Arg(8)->Arg(1000);

}  // namespace
}  // namespace kinviz

BENCHMARK_MAIN();
