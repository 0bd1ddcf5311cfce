// Where the traces get more samples: the Hermite curves reproduce the polynomials of their
// degree, the cubic's error estimate matches its real error, and refinement brings a fast spin
// within the tolerance while a straight, uniform motion gets no sample, all within the bounds.
#include "render/view/trace_refinement.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace kinviz::render {
namespace {

// A point on a circle of radius rho turning at w rad/s while its centre moves at u along x.
TraceState spin(double t, double rho, double w, double u) {
  const double c = std::cos(w * t), s = std::sin(w * t);
  TraceState x;
  x.r = {u * t + rho * c, rho * s, 0};
  x.v = {u - rho * w * s, rho * w * c, 0};
  x.a = {-rho * w * w * c, -rho * w * w * s, 0};
  return x;
}

TEST(TraceRefinement, HermiteCurvesReproducePolynomialsOfTheirDegree) {
  // p(t) = 1 + 2t - t^2 + 0.5t^3 (cubic) and q(t) = p(t) + 0.3t^4 - 0.2t^5 (quintic), per axis.
  const auto state = [](double t, bool quintic) {
    TraceState x;
    const double p = 1 + 2 * t - t * t + 0.5 * t * t * t, dp = 2 - 2 * t + 1.5 * t * t,
                 ddp = -2 + 3 * t;
    const double q = quintic ? 0.3 * std::pow(t, 4) - 0.2 * std::pow(t, 5) : 0.0;
    const double dq = quintic ? 1.2 * std::pow(t, 3) - std::pow(t, 4) : 0.0;
    const double ddq = quintic ? 3.6 * t * t - 4 * std::pow(t, 3) : 0.0;
    x.r = Eigen::Vector3d(p + q, 2 * (p + q), -(p + q));
    x.v = Eigen::Vector3d(dp + dq, 2 * (dp + dq), -(dp + dq));
    x.a = Eigen::Vector3d(ddp + ddq, 2 * (ddp + ddq), -(ddp + ddq));
    return x;
  };
  const double t0 = 0.4, h = 1.3;
  for (const double s : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    const double t = t0 + h * s;
    EXPECT_LT(
        (cubicHermite(state(t0, false), state(t0 + h, false), h, s) - state(t, false).r).norm(),
        1e-12);
    EXPECT_LT(
        (quinticHermite(state(t0, true), state(t0 + h, true), h, s) - state(t, true).r).norm(),
        1e-12);
  }
}

TEST(TraceRefinement, ErrorEstimateMatchesTheCubicsRealError) {
  for (const double h : {0.05, 0.1, 0.2}) {
    const TraceState a = spin(0.0, 1.0, 3.0, 0.5), b = spin(h, 1.0, 3.0, 0.5);
    double real = 0;
    for (int k = 1; k < 100; ++k)
      real = std::max(real,
                      (cubicHermite(a, b, h, k / 100.0) - spin(h * k / 100.0, 1, 3, 0.5).r).norm());
    const double estimate = cubicError(a, b, h);
    EXPECT_GT(estimate, 0.8 * real) << "h = " << h;
    EXPECT_LT(estimate, 1.25 * real) << "h = " << h;
  }
}

TEST(TraceRefinement, FastSpinIsRefinedWithinTheTolerance) {
  // 400 even samples of 40 turns: 36 degrees between samples.
  TraceSampling sampling;
  const double w = 2 * 3.14159265358979 * 40 / 10.0, tolerance = 1e-4;
  for (int k = 0; k < 400; ++k) {
    sampling.times.push_back(10.0 * k / 399.0);
    sampling.states.push_back({spin(sampling.times.back(), 0.5, w, 0.3)});
  }
  int evaluations = 0;
  refineTraces(sampling, tolerance, [&](double t) {
    ++evaluations;
    return std::vector<TraceState>{spin(t, 0.5, w, 0.3)};
  });
  EXPECT_EQ(sampling.times.size(), 400u + std::size_t(evaluations));
  EXPECT_LE(sampling.times.size(), kMaxTraceSamples);
  double worst = 0;
  for (std::size_t k = 0; k + 1 < sampling.times.size(); ++k) {
    const double t0 = sampling.times[k], h = sampling.times[k + 1] - t0;
    ASSERT_GT(h, 0.0);
    for (int j = 1; j < 16; ++j)
      worst = std::max(
          worst, (cubicHermite(sampling.states[k][0], sampling.states[k + 1][0], h, j / 16.0) -
                  spin(t0 + h * j / 16.0, 0.5, w, 0.3).r)
                     .norm());
  }
  std::printf("fast spin: %zu samples (400 even), largest cubic error %.2e (tolerance %.0e)\n",
              sampling.times.size(), worst, tolerance);
  EXPECT_LT(worst, tolerance);
}

TEST(TraceRefinement, PiecesFollowTheErrorAndTheTurn) {
  // The error estimate shrinks with h^4: an interval 16 times over the tolerance wants 2 pieces.
  const double h = 0.05;  // a turn of 8.6 degrees
  const TraceState a = spin(0.0, 1.0, 3.0, 0.0), b = spin(h, 1.0, 3.0, 0.0);
  const double error = cubicError(a, b, h);
  EXPECT_EQ(refinementPieces(a, b, h, 2 * error), 1);
  EXPECT_EQ(refinementPieces(a, b, h, error / 15), 2);
  EXPECT_EQ(refinementPieces(a, b, h, error / 1e9), kTraceMaxPieces);
  // A 36 degree turn wants 4 pieces of 9 degrees, whatever the tolerance.
  const double turn = 36.0 * 3.14159265358979 / 180.0;
  const TraceState c = spin(0.0, 1.0, 1.0, 0.0), d = spin(turn, 1.0, 1.0, 0.0);
  EXPECT_EQ(refinementPieces(c, d, turn, 1.0e-1), 4);
}

TEST(TraceRefinement, StraightUniformMotionNeedsNoSample) {
  TraceSampling sampling;
  for (int k = 0; k < 10; ++k) {
    sampling.times.push_back(k);
    TraceState x;
    x.r = {2.0 * k, 1.0, 0};
    x.v = {2.0, 0, 0};
    sampling.states.push_back({x});
  }
  refineTraces(sampling, 1e-6, [](double) -> std::vector<TraceState> {
    ADD_FAILURE() << "evaluated";
    return {TraceState{}};
  });
  EXPECT_EQ(sampling.times.size(), 10u);
}

TEST(TraceRefinement, SamplesStayWithinTheirLimit) {
  // A spin far too fast for any tolerance: refinement stops at the limit.
  TraceSampling sampling;
  for (int k = 0; k < 2000; ++k) {
    sampling.times.push_back(k / 1999.0);
    sampling.states.push_back({spin(sampling.times.back(), 1.0, 5e4, 0.0)});
  }
  refineTraces(sampling, 1e-9,
               [](double t) { return std::vector<TraceState>{spin(t, 1.0, 5e4, 0.0)}; });
  EXPECT_LE(sampling.times.size(), kMaxTraceSamples);
  EXPECT_GT(sampling.times.size(), kMaxTraceSamples - std::size_t(kTraceMaxPieces));
  for (std::size_t k = 0; k + 1 < sampling.times.size(); ++k)
    EXPECT_LT(sampling.times[k], sampling.times[k + 1]);
}

}  // namespace
}  // namespace kinviz::render
