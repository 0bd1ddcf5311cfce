#pragma once
// The rotation group SO(3): quaternions, angle-axis, the exponential and logarithm maps and the
// left Jacobian.
//
// A rotation vector phi = theta * n (unit axis n, angle theta in rad, right-handed) stands for
// R_IB = exp(hat(phi)): frame B turned by theta about n (n has the same coordinates in I and B).
// Quaternions are Hamilton unit quaternions q = (w, x, y, z) = (cos(theta/2), sin(theta/2) n),
// with R_IB(q) the same turn; the canonical form has w >= 0.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kinviz {

// ---------------------------------------------------------------------------------------------
// Exponential and logarithm
// ---------------------------------------------------------------------------------------------

/// R = exp(hat(phi)) = I + sin(t)/t hat(phi) + (1 - cos(t))/t^2 hat(phi)^2 with t = |phi|
/// (Rodrigues); Taylor series near t = 0.
Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi);
/// phi with exp(hat(phi)) = R and |phi| in [0, pi]; series near angle 0, axis from the
/// symmetric part near angle pi. Throws std::invalid_argument unless R is a rotation (tol 1e-6).
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);
/// Left Jacobian J_l(phi) = I + (1 - cos t)/t^2 hat(phi) + (t - sin t)/t^3 hat(phi)^2, the
/// matrix with d/ds exp(hat(phi + s d)) = hat(J_l(phi) d) exp(hat(phi)) at s = 0.
Eigen::Matrix3d leftJacobianSO3(const Eigen::Vector3d& phi);
/// J_l(phi)^-1 = I - hat(phi)/2 + (1 - (t/2) cot(t/2))/t^2 hat(phi)^2, defined for |phi| < 2 pi.
Eigen::Matrix3d leftJacobianInverseSO3(const Eigen::Vector3d& phi);

// ---------------------------------------------------------------------------------------------
// Angle-axis
// ---------------------------------------------------------------------------------------------

/// A turn by `angle` (rad) about the unit vector `axis`.
struct AngleAxis {
  double angle = 0.0;  ///< in [0, pi] when returned by angleAxisFromRotation
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit length
};

/// Angle in [0, pi] and unit axis of R (axis = x for angle 0; at angle pi either sign).
AngleAxis angleAxisFromRotation(const Eigen::Matrix3d& R);
/// R_IB for a turn by `angle` about `axis` (normalised here); throws std::invalid_argument if the
/// axis is zero or not finite.
Eigen::Matrix3d rotationFromAngleAxis(double angle, const Eigen::Vector3d& axis);
/// rotationFromAngleAxis(aa.angle, aa.axis).
Eigen::Matrix3d rotationFromAngleAxis(const AngleAxis& aa);

// ---------------------------------------------------------------------------------------------
// Quaternions
// ---------------------------------------------------------------------------------------------

/// q or -q (the same rotation), whichever has w > 0; for w = 0 the first nonzero of x, y, z > 0.
Eigen::Quaterniond canonicalQuaternion(const Eigen::Quaterniond& q);
/// The canonical unit quaternion of R (Shepperd's method, robust for every angle).
Eigen::Quaterniond quaternionFromRotation(const Eigen::Matrix3d& R);
/// R_IB of a quaternion, normalised first; throws std::invalid_argument if |q| is 0 or not finite.
Eigen::Matrix3d rotationFromQuaternion(const Eigen::Quaterniond& q);
/// The quaternion exp of a rotation vector: (cos(t/2), sin(t/2)/t phi), canonicalised.
Eigen::Quaterniond quaternionFromRotationVector(const Eigen::Vector3d& phi);

}  // namespace kinviz
