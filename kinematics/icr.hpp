#pragma once
// Instantaneous centres of rotation (planar motion in the xy plane of I) and the
// instantaneous screw axis (spatial motion).

#include <Eigen/Geometry>
#include <vector>

#include "kinematics/evaluate.hpp"

namespace kinviz {

/// Instantaneous centre of rotation. When the angular velocity vanishes the motion is a pure
/// translation and the ICR is at infinity, in the direction perpendicular to the velocity.
struct Icr {
  bool at_infinity = false;
  Eigen::Vector3d I_r_OC = Eigen::Vector3d::Zero();     ///< the ICR, when finite (z = that of P)
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< at infinity: unit, perpendicular to v
};

/// Angular speeds below this (rad/s) count as zero: the ICR is at infinity.
inline constexpr double kIcrOmegaEpsilon = 1e-9;

/// ICR of a body in planar motion from one of its points: r_ICR = r_P + (omega x v_P) / |omega|^2.
Icr planarIcr(const Eigen::Vector3d& I_r_OP, const Eigen::Vector3d& I_v_P,
              const Eigen::Vector3d& I_omega);

/// ICR of the frame of `state` relative to I.
Icr planarIcr(const NodeState& state);

/// Instant centre of body j relative to body i (the point where both have the same velocity).
Icr relativeIcr(const NodeState& i, const NodeState& j);

/// Instantaneous screw axis of a spatial motion: the points P + (omega x v_P) / |omega|^2 + s
/// omega, pitch h = omega . v_P / |omega|^2. pure_translation when omega = 0 (direction = v / |v|).
struct ScrewAxis {
  bool pure_translation = false;
  Eigen::Vector3d I_r_OA = Eigen::Vector3d::Zero();  ///< a point on the axis
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double pitch = 0.0;  ///< metres per radian
  double angular_speed = 0.0;
};

/// Screw axis of the frame of `state` relative to I.
ScrewAxis screwAxis(const NodeState& state);

/// The two centrodes of a body (frame) relative to another (or I, relative = 0): the fixed
/// centrode is the ICR in the reference frame over time, the moving centrode the ICR in the
/// body's own frame. Samples at infinity are left out.
struct Centrodes {
  std::vector<double> times;
  std::vector<Eigen::Vector3d> fixed;   ///< in the reference frame's coordinates
  std::vector<Eigen::Vector3d> moving;  ///< in the body frame's coordinates
};

/// Samples the centrodes of `frame` relative to `relative_to` at the given times.
Centrodes sampleCentrodes(const Model& model, Data& data, int frame, int relative_to,
                          const std::vector<double>& times);

}  // namespace kinviz
