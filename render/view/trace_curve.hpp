#pragma once
// The drawn curve of a trace: between the motion's trace samples (exact positions and
// velocities, trace_refinement.hpp) the cubic Hermite curve, cut into chords that stay within a
// tolerance of it. Part of the draw-list step: it interpolates what it is given and evaluates
// nothing.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace kinviz::render {

/// At most this many chords for one interval between two trace samples (docs/limits.md).
inline constexpr int kMaxChordsPerTraceInterval = 64;
/// Largest distance of the drawn chords from the cubic curve, in output pixels.
inline constexpr float kTraceChordTolerancePx = 0.1f;

/// A position and velocity of a traced point at one time.
struct TraceKnot {
  double t = 0;
  Eigen::Vector3f r = Eigen::Vector3f::Zero(), v = Eigen::Vector3f::Zero();
};

/// How many chords keep the cubic from a to b within `tolerance` (world units) of them: Wang's
/// bound on the second differences of its Bézier control polygon, at most
/// kMaxChordsPerTraceInterval.
int hermiteChords(const TraceKnot& a, const TraceKnot& b, float tolerance);

/// The trace between times `from` and `to` as polyline points: samples r, v at times
/// (increasing), the cubic cut exactly at `from` and `to`; `end`, when given, is the exact state
/// at `to` (the point now) and replaces the interpolated one. Empty when the span holds no
/// sample interval.
std::vector<Eigen::Vector3f> traceCurve(const std::vector<double>& times,
                                        const std::vector<Eigen::Vector3f>& r,
                                        const std::vector<Eigen::Vector3f>& v, double from,
                                        double to, float tolerance,
                                        const std::optional<TraceKnot>& end = std::nullopt);

}  // namespace kinviz::render
