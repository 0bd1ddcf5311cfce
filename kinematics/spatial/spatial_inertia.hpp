#pragma once
// The inertia of a rigid body: mass m, centre of mass C and the rotational inertia I_C about C,
// all in the coordinates of one frame N (the body's frame), and what it does to spatial vectors.
//
// The momentum of the body moving with the twist v = (omega, v_N) at N's origin is
//   h = I v:  linear  p = m (v_N + omega x N_r_NC),
//             angular L_N = I_C omega + N_r_NC x p     (about N's origin),
// and its kinetic energy is T = 1/2 v . (I v).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "kinematics/spatial/spatial_vector.hpp"

namespace kinviz {

/// What is non-physical about a mass and a rotational inertia about the centre of mass, or
/// nothing: m >= 0; I_C symmetric with eigenvalues >= 0 that satisfy the triangle inequality
/// (I_1 + I_2 >= I_3 for every order). Zero eigenvalues (point masses, thin rods) are allowed.
std::optional<std::string> inertiaProblem(double mass, const Eigen::Matrix3d& I_C);

/// Rigid-body inertia in the coordinates of one frame: m >= 0 and a physical I_C (see
/// inertiaProblem).
class SpatialInertia {
 public:
  /// No mass.
  SpatialInertia();
  /// m, N_r_NC and I_C (about C, in N's coordinates); throws std::invalid_argument with
  /// inertiaProblem's text when they are not physical.
  SpatialInertia(double mass, const Eigen::Vector3d& N_r_NC, const Eigen::Matrix3d& I_C);

  /// m.
  double mass() const { return mass_; }
  /// N_r_NC, the centre of mass.
  const Eigen::Vector3d& centreOfMass() const { return com_; }
  /// I_C, the rotational inertia about the centre of mass.
  const Eigen::Matrix3d& rotationalInertia() const { return I_C_; }
  /// I_N = I_C + m (|c|^2 E - c c^T), the rotational inertia about N's origin.
  Eigen::Matrix3d rotationalInertiaAtOrigin() const;

  /// h = I v, the momentum of the body moving with v.
  Force operator*(const Motion& v) const {
    const Eigen::Vector3d p = mass_ * (v.linear() - com_.cross(v.angular()));
    return {I_C_ * v.angular() + com_.cross(p), p};
  }
  /// T = 1/2 v . (I v).
  double kineticEnergy(const Motion& v) const { return 0.5 * dot(v, *this * v); }

  /// The two bodies welded together (both in the same frame's coordinates).
  SpatialInertia operator+(const SpatialInertia& other) const;
  SpatialInertia& operator+=(const SpatialInertia& other);
  /// The same body in the coordinates of P, given N's placement in P (R_PN, P_r_PN).
  SpatialInertia expressedIn(const Eigen::Matrix3d& R_PN, const Eigen::Vector3d& P_r_PN) const;

  /// True if mass, centre of mass and rotational inertia agree to within tol.
  bool isApprox(const SpatialInertia& other, double tol = 1e-12) const;

 private:
  double mass_;
  Eigen::Vector3d com_;
  Eigen::Matrix3d I_C_;
};

}  // namespace kinviz
