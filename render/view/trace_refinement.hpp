#pragma once
// Where a trace needs samples: adaptive refinement of the sample times of the points' traces
// from their exact states. Part of the evaluation step (motion samples): it asks for the exact
// position, velocity and acceleration of every traced point at the times it chooses and decides
// nothing about the picture.
//
// Between two samples the picture draws the cubic Hermite curve of the two positions and exact
// velocities (trace_curve.hpp). Its error is estimated without a further evaluation: the quintic
// Hermite curve of the same samples with their exact accelerations is two orders closer to the
// true path, so the distance between the two, at a quarter, half and three quarters of the
// interval, is the cubic's error. An interval is divided (more exact samples inside it) while
// that estimate is above the tolerance or the velocity turns by more than kTraceMaxTurnDeg
// between its ends over a chord longer than the tolerance (so a sample rate that nearly aliases
// a spin is caught too), into as many equal pieces as the estimate asks for (the cubic's error
// shrinks with the fourth power of the length, the turn with the length), at most
// kTraceMaxPieces, in passes over the whole span in time order (an evaluation of a simulated
// motion continues from the one before or from the integrator's kept state nearest before it,
// kinematics/dynamics/simulation.hpp, so a pass integrates only the intervals it divides), at most
// kTraceRefinePasses passes and kMaxTraceSamples samples in all.

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace kinviz::render {

/// At most this many sample times for the traces of one motion (docs/limits.md).
inline constexpr std::size_t kMaxTraceSamples = 16384;
/// At most this many passes of refinement, each dividing an interval into at most
/// kTraceMaxPieces.
inline constexpr int kTraceRefinePasses = 8;
inline constexpr int kTraceMaxPieces = 16;
/// Tolerance of the drawn curve, relative to the size of the mechanism.
inline constexpr double kTraceRelativeTolerance = 1e-4;
/// Largest turn of the velocity direction over one interval.
inline constexpr double kTraceMaxTurnDeg = 10.0;

/// The exact state of one traced point at one instant.
struct TraceState {
  Eigen::Vector3d r = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero(),
                  a = Eigen::Vector3d::Zero();
};

/// Samples of every trace at shared times (increasing): states[k][i] is trace i at times[k].
struct TraceSampling {
  std::vector<double> times;
  std::vector<std::vector<TraceState>> states;
};

/// The states of every traced point at time t (an exact evaluation).
using TraceEvaluator = std::function<std::vector<TraceState>(double t)>;

/// The cubic Hermite point at s in [0, 1] of an interval of length h.
Eigen::Vector3d cubicHermite(const TraceState& a, const TraceState& b, double h, double s);
/// The quintic Hermite point (positions, velocities and accelerations) at s in [0, 1].
Eigen::Vector3d quinticHermite(const TraceState& a, const TraceState& b, double h, double s);
/// The estimated largest distance of the cubic Hermite curve of one interval from the path.
double cubicError(const TraceState& a, const TraceState& b, double h);
/// Into how many equal pieces the interval from a to b (length h) is to be divided: 1 when
/// its cubic is within the tolerance and its velocity turns less than kTraceMaxTurnDeg, else
/// what the error estimate and the turn ask for, 2 .. kTraceMaxPieces.
int refinementPieces(const TraceState& a, const TraceState& b, double h, double tolerance);

/// Adds samples (evaluated by `at`) where needed so that every interval is within `tolerance`
/// (world units), within the bounds above.
void refineTraces(TraceSampling& sampling, double tolerance, const TraceEvaluator& at);

}  // namespace kinviz::render
