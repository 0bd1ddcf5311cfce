// Closed loops under forward dynamics: integration steps per second of four_bar_dynamics (one
// simulated crank, two solved angles, the KKT system of docs/dynamics.md "Closed loops" in every
// RK4 stage and the projection onto the constraints after every step), from a fresh Data (no
// cached state) to t = 1 s: 1000 RK4 steps of 1 ms. Also the parts of a step on their own at one
// state of the run: one KKT solve (CRBA, RNEA, loop Jacobian and J̇q̇, the LU of the KKT matrix)
// and one projection of a state pushed off the constraint by 1e-9 (position and velocity).
#include <benchmark/benchmark.h>

#include "bench/simulated_example.hpp"
#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/dynamics/loop_dynamics.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace {

using namespace kinviz;

Scene fourBar() {
  return bench::exampleScene("four_bar_dynamics");
}

void BM_FourBarDynamics_Steps(benchmark::State& st) {
  bench::simulateOneSecond(st, fourBar());
}
BENCHMARK(BM_FourBarDynamics_Steps)->Unit(benchmark::kMillisecond);

// The state (q, qd) of every coordinate at t = 1.3 s of the run.
void stateAt(const Model& m, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  Data data(m);
  evaluate(m, data, 1.3);
  q.resize(3);
  qd.resize(3);
  for (int i = 0; i < 3; ++i) q(i) = data.q[std::size_t(i)].v, qd(i) = data.q[std::size_t(i)].d;
}

void BM_FourBarDynamics_KktSolve(benchmark::State& st) {
  const Scene s = fourBar();
  const Model& m = s.model;
  Eigen::VectorXd q, qd;
  stateAt(m, q, qd);
  DynamicsData dd(m);
  LoopDynamics loops(m, {0, 1, 2});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
  for (auto _ : st) {
    const Eigen::VectorXd& h = rnea(m, dd, q, qd, zero);
    const Eigen::VectorXd rhs = -h;
    const Eigen::MatrixXd& M = crba(m, dd, q);
    loops.evaluate(q, qd, zero);
    benchmark::DoNotOptimize(loops.accelerations(M, rhs).data());
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_FourBarDynamics_KktSolve)->Unit(benchmark::kMicrosecond);

void BM_FourBarDynamics_Projection(benchmark::State& st) {
  const Scene s = fourBar();
  const Model& m = s.model;
  Eigen::VectorXd q0, qd0;
  stateAt(m, q0, qd0);
  DynamicsData dd(m);
  LoopDynamics loops(m, {0, 1, 2});
  const Eigen::MatrixXd M = crba(m, dd, q0);
  for (auto _ : st) {
    Eigen::VectorXd q = q0 + Eigen::Vector3d(1e-9, -2e-9, 1e-9),
                    qd = qd0 + Eigen::Vector3d(1e-9, 0, -1e-9);
    loops.project(1.3, q, qd, M);
    benchmark::DoNotOptimize(q.data());
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_FourBarDynamics_Projection)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
