// Simulation speed: integration steps per second of the built-in simulated examples, from a fresh
// Data (no cached state) to t = 1 s (1000 RK4 steps of 1 ms): double_pendulum (two double
// pendulums, unforced: the articulated-body algorithm only) and two_link_pd (PD + gravity
// compensation force laws with gravity(c) evaluated in every RK4 stage, next to a scripted
// reference arm: the mass-matrix path). Reported as items (steps) per second.
#include <benchmark/benchmark.h>

#include "bench/simulated_example.hpp"

namespace {

using namespace kinviz;

void simulate(benchmark::State& st, const char* name) {
  bench::simulateOneSecond(st, bench::exampleScene(name));
}

void BM_Simulate_double_pendulum(benchmark::State& st) {
  simulate(st, "double_pendulum");
}
BENCHMARK(BM_Simulate_double_pendulum)->Unit(benchmark::kMillisecond);

void BM_Simulate_two_link_pd(benchmark::State& st) {
  simulate(st, "two_link_pd");
}
BENCHMARK(BM_Simulate_two_link_pd)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
