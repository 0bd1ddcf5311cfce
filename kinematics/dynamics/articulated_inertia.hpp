#pragma once
// Articulated-body inertia (Featherstone): the 6x6 symmetric operator f = I^A a + p^A of a body
// with the subtree it carries, kept as three named 3x3 blocks in one frame's coordinates:
//   n = angular * omega + coupling * v,    f = coupling^T * omega + linear * v.
// A rigid body's inertia is the special case angular = I_N, coupling = m hat(c), linear = m E.

#include <Eigen/Core>

#include "kinematics/multibody/node_transform.hpp"
#include "kinematics/spatial/spatial_inertia.hpp"
#include "kinematics/spatial/spatial_vector.hpp"

namespace kinviz {

/// Articulated-body inertia in one frame's coordinates (symmetric positive semi-definite).
struct ArticulatedInertia {
  Eigen::Matrix3d angular = Eigen::Matrix3d::Zero();   ///< moment per angular velocity
  Eigen::Matrix3d coupling = Eigen::Matrix3d::Zero();  ///< moment per linear velocity
  Eigen::Matrix3d linear = Eigen::Matrix3d::Zero();    ///< force per linear velocity

  /// The rigid body's inertia as a 6x6 operator.
  static ArticulatedInertia fromRigid(const SpatialInertia& I);

  /// I^A m.
  Force operator*(const Motion& m) const {
    return {angular * m.angular() + coupling * m.linear(),
            coupling.transpose() * m.angular() + linear * m.linear()};
  }
  /// I^A - U U^T / D (the joint's own direction removed; U a force, D > 0).
  void subtractOuter(const Force& U, double inv_D);
  /// X^T I^A X: the same operator in the parent's coordinates about the parent's origin, for the
  /// child's placement X in the parent; added to `parent`.
  void addToParent(const NodeTransform& X, ArticulatedInertia& parent) const;
};

}  // namespace kinviz
