// The drawn curve of a trace: a straight, uniform piece is one chord, a curved one as many as
// keep the chords within the tolerance of the cubic (at most the limit), the curve is cut
// exactly at its two times and ends at the exact state it is given.
#include "render/view/trace_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace kinviz::render {
namespace {

// A unit circle turning at 1 rad/s: samples every `step` seconds from 0 to `end`.
struct Circle {
  std::vector<double> t;
  std::vector<Eigen::Vector3f> r, v;
};
Circle circle(double step, double end) {
  Circle c;
  for (double t = 0; t <= end + 1e-9; t += step) {
    c.t.push_back(t);
    c.r.emplace_back(float(std::cos(t)), float(std::sin(t)), 0.0f);
    c.v.emplace_back(float(-std::sin(t)), float(std::cos(t)), 0.0f);
  }
  return c;
}

// Largest distance of the points from the unit circle.
float offCircle(const std::vector<Eigen::Vector3f>& points) {
  float worst = 0;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    // The chord's middle is where it is farthest inside.
    worst = std::max(worst, std::abs(points[k].norm() - 1.0f));
    worst = std::max(worst, std::abs((0.5f * (points[k] + points[k + 1])).norm() - 1.0f));
  }
  return worst;
}

TEST(TraceCurve, StraightUniformPieceIsOneChord) {
  const TraceKnot a{0.0, {0, 0, 0}, {1, 0, 0}}, b{2.0, {2, 0, 0}, {1, 0, 0}};
  EXPECT_EQ(hermiteChords(a, b, 1e-4f), 1);
}

TEST(TraceCurve, CurvedPieceHasChordsWithinTheTolerance) {
  const Circle c = circle(0.5, 6.0);
  for (const float tolerance : {1e-2f, 1e-3f, 1e-4f}) {
    const auto points = traceCurve(c.t, c.r, c.v, 0.0, 6.0, tolerance);
    // The cubic itself is within 3e-4 of the circle at 0.5 rad steps (h^4 / 384 / ...).
    EXPECT_LT(offCircle(points), tolerance + 3e-4f) << tolerance;
    EXPECT_GT(points.size(), c.t.size()) << tolerance;
  }
  const TraceKnot a{0.0, {1, 0, 0}, {0, 1, 0}}, b{3.0, {-1, 0, 0}, {0, -1, 0}};
  EXPECT_EQ(hermiteChords(a, b, 1e-9f), kMaxChordsPerTraceInterval);
}

TEST(TraceCurve, CutExactlyAtItsTimesAndEndsAtTheGivenState) {
  const Circle c = circle(0.25, 4.0);
  const auto points = traceCurve(c.t, c.r, c.v, 1.1, 2.9, 1e-4f);
  ASSERT_GE(points.size(), 2u);
  EXPECT_NEAR(std::atan2(points.front().y(), points.front().x()), 1.1, 2e-4);
  EXPECT_NEAR(std::atan2(points.back().y(), points.back().x()), 2.9, 2e-4);
  // The exact state now, between two samples: the curve ends there.
  const TraceKnot now{2.9,
                      {float(std::cos(2.9)), float(std::sin(2.9)), 0.0f},
                      {float(-std::sin(2.9)), float(std::cos(2.9)), 0.0f}};
  const auto ended = traceCurve(c.t, c.r, c.v, 0.0, 2.9, 1e-4f, now);
  EXPECT_EQ(ended.back(), now.r);
  EXPECT_EQ(ended.front(), c.r.front());
  EXPECT_LT(offCircle(ended), 5e-4f);
  EXPECT_TRUE(traceCurve(c.t, c.r, c.v, 2.0, 2.0, 1e-4f).empty());
  EXPECT_TRUE(traceCurve({0.0}, {c.r[0]}, {c.v[0]}, 0.0, 1.0, 1e-4f).empty());
}

}  // namespace
}  // namespace kinviz::render
