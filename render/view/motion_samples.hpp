#pragma once
// What spans the whole motion of a scene, sampled once over its time span: the bounds (for
// auto-framing), the traces, the centrodes, the places the legend must avoid and the states
// the framing fits.

#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/view/view_options.hpp"

namespace kinviz::render {

/// What spans the whole motion, sampled once over the scene's time span: the bounds (for
/// auto-framing), the traces, the centrodes and the places the picture shows at some time
/// (for the legend's corner).
struct MotionSamples {
  std::vector<double> times;                         ///< even sample times (centrodes, bounds)
  std::vector<double> trace_times;                   ///< of traces: even, refined (motion_traces)
  std::vector<std::vector<Eigen::Vector3f>> traces;  ///< per show.traces entry, at trace_times
  std::vector<std::vector<Eigen::Vector3f>> trace_velocities;  ///< exact, as traces
  struct CentrodeTrace {
    std::vector<std::vector<Eigen::Vector3f>> fixed;   ///< pieces in I (breaks at infinity)
    std::vector<std::vector<Eigen::Vector3d>> moving;  ///< pieces in the body's frame
  };
  std::vector<CentrodeTrace> centrodes;      ///< per show.centrodes entry
  Eigen::AlignedBox3d bounds;                ///< of the whole motion
  double characteristic = 1.0;               ///< size of the mechanism (world units)
  std::vector<Eigen::Vector3f> places;       ///< frame origins, points, velocity arrows over time
  std::vector<Eigen::Vector3f> body_places;  ///< along the bodies (link bars, centres) over time
  std::vector<std::pair<double, double>> coordinate_ranges;  ///< per coordinate: min, max of q
  std::vector<Data> instants;  ///< the state at every 8th sample time and the last (framing)
};

/// Samples the motion over the scene's time span (one evaluation per sample). Throws LoopError
/// if a loop cannot close.
MotionSamples sampleMotion(const kinviz::Scene& scene, const ViewOptions& options);

}  // namespace kinviz::render
