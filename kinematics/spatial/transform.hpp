#pragma once
// Homogeneous transformations T_IB = [R_IB I_r_IB; 0 1] and the SE(3) exponential and logarithm.
//
// I_r_OP = I_r_OB + R_IB * B_r_BP, or in homogeneous form
//   (I_r_OP; 1) = [R_IB I_r_OB; 0 1] (B_r_BP; 1),
// where O is the origin of I and B the origin of frame B. Transforms compose as
// T_IC = T_IB * T_BC and invert as T_BI = T_IB^-1 = [R_IB^T, -R_IB^T I_r_OB; 0 1].

#include <Eigen/Core>

namespace kinviz {

/// A rigid transform T_IB: rotation R_IB (orthonormal, det +1) and translation I_r_OB (the
/// origin of B seen from the origin of I, in I's coordinates).
class Transform {
 public:
  /// The identity transform.
  Transform();
  /// T_IB from R_IB and I_r_OB; throws std::invalid_argument unless R_IB is a rotation matrix
  /// (tolerance 1e-6) and the translation is finite.
  Transform(const Eigen::Matrix3d& R_IB, const Eigen::Vector3d& I_r_OB);
  /// T_IB from a 4x4 matrix [R_IB I_r_OB; 0 0 0 1]; throws std::invalid_argument naming the
  /// offending part otherwise.
  explicit Transform(const Eigen::Matrix4d& T_IB);

  /// A pure rotation [R_IB 0; 0 1] (checked as in the constructor).
  static Transform fromRotation(const Eigen::Matrix3d& R_IB);
  /// A pure translation [I 0; I_r_OB 1].
  static Transform fromTranslation(const Eigen::Vector3d& I_r_OB);

  /// R_IB.
  const Eigen::Matrix3d& rotation() const { return R_IB_; }
  /// I_r_OB.
  const Eigen::Vector3d& translation() const { return I_r_OB_; }
  /// The seeds' 4x4 matrix [R_IB I_r_OB; 0 1].
  Eigen::Matrix4d matrix() const;

  /// T_BI = [R_IB^T, -R_IB^T I_r_OB; 0 1].
  Transform inverse() const;
  /// T_IC = T_IB * T_BC.
  Transform operator*(const Transform& T_BC) const;

  /// I_r_OP = I_r_OB + R_IB * B_r_BP: a point (position vector) from B's to I's coordinates.
  Eigen::Vector3d transformPoint(const Eigen::Vector3d& B_r_BP) const;
  /// I_v = R_IB * B_v: a direction, velocity or other free vector (no translation).
  Eigen::Vector3d transformDirection(const Eigen::Vector3d& B_v) const;

  /// True if rotations and translations agree to within tol element-wise.
  bool isApprox(const Transform& other, double tol = 1e-12) const;

 private:
  struct Unchecked {};
  Transform(Unchecked, const Eigen::Matrix3d& R_IB, const Eigen::Vector3d& I_r_OB);

  Eigen::Matrix3d R_IB_;
  Eigen::Vector3d I_r_OB_;
};

// ---------------------------------------------------------------------------------------------
// SE(3) exponential and logarithm
// ---------------------------------------------------------------------------------------------

/// Twist coordinates of se(3), named so the [v; w] / [w; v] order never matters: the 4x4 matrix
/// hat(xi) = [hat(angular) linear; 0 0].
struct Se3Tangent {
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  ///< rotation part phi
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   ///< translation part rho
};

/// exp(hat(xi)) = [exp(hat(phi)), J_l(phi) rho; 0 1] (J_l the left Jacobian of SO(3)).
/// For a body whose twist in its own coordinates is constant, T(t) = T(0) * expSE3(t xi).
Transform expSE3(const Se3Tangent& xi);
/// xi with expSE3(xi) = T and |xi.angular| in [0, pi]: phi = logSO3(R), rho = J_l(phi)^-1 r.
Se3Tangent logSE3(const Transform& T);
/// The 4x4 matrix hat(xi) = [hat(angular) linear; 0 0].
Eigen::Matrix4d hatSE3(const Se3Tangent& xi);

}  // namespace kinviz
