#pragma once
// Instantaneous centres of rotation (planar motion in the xy plane of I) and the
// instantaneous screw axis (spatial motion).

#include <Eigen/Geometry>
#include <vector>

#include "kinematics/multibody/evaluate.hpp"

namespace kinviz {

/// Instantaneous centre of rotation. When the angular velocity vanishes (relative to the
/// velocities involved, see kIcrRelativeTolerance) the motion is a pure translation and the ICR
/// is at infinity, in the direction perpendicular to the velocity; a body with no angular
/// velocity and no velocity is at rest and has no ICR.
struct Icr {
  bool at_rest = false;  ///< omega = 0 and v = 0: every point is an ICR; neither field is set
  bool at_infinity = false;
  Eigen::Vector3d I_r_OC = Eigen::Vector3d::Zero();     ///< the ICR, when finite (z = that of P)
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< at infinity: unit, perpendicular to v
};

/// The planar ICR is at infinity (and a screw motion a pure translation) when it would lie farther
/// from P than 1e12 times the scene scale |r_P| + 1 m: |omega| (|r_P| + 1 m) <= 1e-12 |v_P|. The
/// test scales with the velocities, so a slowly turning body (5e-10 rad/s about a fixed pivot)
/// still has its ICR at the pivot.
inline constexpr double kIcrRelativeTolerance = 1e-12;

/// ICR of a body in planar motion from one of its points: r_ICR = r_P + (omega x v_P) / |omega|^2.
Icr planarIcr(const Eigen::Vector3d& I_r_OP, const Eigen::Vector3d& I_v_P,
              const Eigen::Vector3d& I_omega);

/// ICR of the frame of `state` relative to I.
Icr planarIcr(const NodeState& state);

/// Instant centre of body j relative to body i (the point where both have the same velocity).
Icr relativeIcr(const NodeState& i, const NodeState& j);

/// Instantaneous screw axis of a spatial motion: the points P + (omega x v_P) / |omega|^2 + s
/// omega, pitch h = omega . v_P / |omega|^2. pure_translation when omega vanishes relative to v
/// (kIcrRelativeTolerance; direction = v / |v|); at_rest when omega = 0 and v = 0 (no axis).
struct ScrewAxis {
  bool at_rest = false;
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
/// body's own frame. Samples at infinity or at rest are left out.
struct Centrodes {
  std::vector<double> times;
  std::vector<Eigen::Vector3d> fixed;   ///< in the reference frame's coordinates
  std::vector<Eigen::Vector3d> moving;  ///< in the body frame's coordinates
};

/// Samples the centrodes of `frame` relative to `relative_to` at the given times.
Centrodes sampleCentrodes(const Model& model, Data& data, int frame, int relative_to,
                          const std::vector<double>& times);

}  // namespace kinviz
