// ns/call of the kinematics core: Euler angles, rates, SO(3)/SE(3) exp/log, transforms and
// velocity transfer.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <array>
#include <random>

#include "kinematics/spatial/euler.hpp"
#include "kinematics/spatial/rigid_body.hpp"
#include "kinematics/spatial/rotation.hpp"
#include "kinematics/spatial/so3.hpp"
#include "kinematics/spatial/transform.hpp"

namespace {

using namespace kinviz;

constexpr int kSamples = 256;

struct Samples {
  std::array<Eigen::Vector3d, kSamples> angles;
  std::array<Eigen::Vector3d, kSamples> rates;
  std::array<Eigen::Vector3d, kSamples> phi;
  std::array<Eigen::Matrix3d, kSamples> rotations;
  std::array<Transform, kSamples> transforms;
  std::array<Se3Tangent, kSamples> tangents;

  Samples() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    auto vec = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
    for (int n = 0; n < kSamples; ++n) {
      angles[n] = vec();
      rates[n] = vec();
      phi[n] = 2.0 * vec().normalized() * std::abs(u(rng));
      rotations[n] = expSO3(phi[n]);
      transforms[n] = Transform(rotations[n], vec());
      tangents[n] = Se3Tangent{phi[n], vec()};
    }
  }
};

const Samples& samples() {
  static const Samples s;
  return s;
}

void BM_EulerToRotation(benchmark::State& state) {
  const Samples& s = samples();
  const EulerSequence seq = EulerSequence::all()[state.range(0)];
  int n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(eulerToRotation(seq, s.angles[n++ % kSamples]));
  }
  state.SetLabel(seq.name());
}
BENCHMARK(BM_EulerToRotation)
    ->Arg(5)
    ->Arg(10)
    ->Arg(12);  // intrinsic zyx, intrinsic zxz, extrinsic xyz

void BM_RotationToEuler(benchmark::State& state) {
  const Samples& s = samples();
  const EulerSequence seq = EulerSequence::all()[state.range(0)];
  int n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rotationToEuler(seq, s.rotations[n++ % kSamples]));
  }
  state.SetLabel(seq.name());
}
BENCHMARK(BM_RotationToEuler)->Arg(5)->Arg(10)->Arg(12);

void BM_EulerRatesToAngularVelocity(benchmark::State& state) {
  const Samples& s = samples();
  const ExpressedIn frame = state.range(0) == 0 ? ExpressedIn::Inertial : ExpressedIn::Body;
  int n = 0;
  for (auto _ : state) {
    const int k = n++ % kSamples;
    benchmark::DoNotOptimize(
        eulerRatesToAngularVelocity(kTaitBryanZyx, s.angles[k], s.rates[k], frame));
  }
  state.SetLabel(state.range(0) == 0 ? "zyx inertial" : "zyx body");
}
BENCHMARK(BM_EulerRatesToAngularVelocity)->Arg(0)->Arg(1);

void BM_AngularVelocityToEulerRates(benchmark::State& state) {
  const Samples& s = samples();
  int n = 0;
  for (auto _ : state) {
    const int k = n++ % kSamples;
    benchmark::DoNotOptimize(
        angularVelocityToEulerRates(kTaitBryanZyx, s.angles[k], s.rates[k], ExpressedIn::Body));
  }
}
BENCHMARK(BM_AngularVelocityToEulerRates);

void BM_EulerAngularAcceleration(benchmark::State& state) {
  const Samples& s = samples();
  int n = 0;
  for (auto _ : state) {
    const int k = n++ % kSamples;
    benchmark::DoNotOptimize(eulerAccelerationsToAngularAcceleration(
        kEulerZxz, s.angles[k], s.rates[k], s.phi[k], ExpressedIn::Inertial));
  }
}
BENCHMARK(BM_EulerAngularAcceleration);

void BM_ExpSO3(benchmark::State& state) {
  const Samples& s = samples();
  int n = 0;
  for (auto _ : state) benchmark::DoNotOptimize(expSO3(s.phi[n++ % kSamples]));
}
BENCHMARK(BM_ExpSO3);

void BM_LogSO3(benchmark::State& state) {
  const Samples& s = samples();
  int n = 0;
  for (auto _ : state) benchmark::DoNotOptimize(logSO3(s.rotations[n++ % kSamples]));
}
BENCHMARK(BM_LogSO3);

void BM_ExpSE3(benchmark::State& state) {
  const Samples& s = samples();
  int n = 0;
  for (auto _ : state) benchmark::DoNotOptimize(expSE3(s.tangents[n++ % kSamples]));
}
BENCHMARK(BM_ExpSE3);

void BM_LogSE3(benchmark::State& state) {
  const Samples& s = samples();
  int n = 0;
  for (auto _ : state) benchmark::DoNotOptimize(logSE3(s.transforms[n++ % kSamples]));
}
BENCHMARK(BM_LogSE3);

void BM_TransformCompose(benchmark::State& state) {
  const Samples& s = samples();
  int n = 0;
  for (auto _ : state) {
    const int k = n++ % kSamples;
    benchmark::DoNotOptimize(s.transforms[k] * s.transforms[(k + 1) % kSamples]);
  }
}
BENCHMARK(BM_TransformCompose);

void BM_TransformInverse(benchmark::State& state) {
  const Samples& s = samples();
  int n = 0;
  for (auto _ : state) benchmark::DoNotOptimize(s.transforms[n++ % kSamples].inverse());
}
BENCHMARK(BM_TransformInverse);

void BM_PointVelocity(benchmark::State& state) {
  const Samples& s = samples();
  int n = 0;
  for (auto _ : state) {
    const int k = n++ % kSamples;
    benchmark::DoNotOptimize(pointVelocity(s.rates[k], s.phi[k], s.angles[k]));
  }
}
BENCHMARK(BM_PointVelocity);

}  // namespace

BENCHMARK_MAIN();
