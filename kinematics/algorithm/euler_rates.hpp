#pragma once
// The Euler-rate matrix of a three-angle joint (a spherical or free joint's Euler or Tait-Bryan
// angles) at the evaluated state: omega_rel = E(q) qd, with omega_rel the joint frame B's angular
// velocity relative to its parent and qd the three angle rates in the order they are applied.
// The columns of E are the three rotation axes, each turned by the angles before it: in I (E_I,
// components of I) and in B (E_B = R_IB^T E_I). det E = +/- cos q2 (Tait-Bryan) or sin q2
// (proper Euler); E has an inverse, qd = E^-1 omega_rel, except at gimbal lock.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// |det E| at or below which E is reported as having no inverse (kEulerSingularityTolerance).
inline constexpr double kEulerRateInverseTolerance = 1e-12;

/// A frame whose joint is three revolute nodes (spherical, or the rotation of a free joint).
struct EulerJoint {
  int frame = -1;
  std::array<int, 3> nodes{-1, -1, -1};        ///< the rotation nodes, in chain order
  std::array<int, 3> coordinates{-1, -1, -1};  ///< their coordinates q1, q2, q3
};

/// The three-angle joints of a model, in frame order.
std::vector<EulerJoint> eulerJoints(const Model& model);

struct JointEulerRates {
  Eigen::Matrix3d E_I = Eigen::Matrix3d::Zero(), E_B = Eigen::Matrix3d::Zero();
  double det = 0.0;                              ///< det E_I (= det E_B)
  bool invertible = false;                       ///< |det| > kEulerRateInverseTolerance
  Eigen::Matrix3d E_I_inverse, E_B_inverse;      ///< NaN when not invertible
  Eigen::Vector3d qd = Eigen::Vector3d::Zero();  ///< the angle rates
  Eigen::Vector3d I_omega_rel = Eigen::Vector3d::Zero(), B_omega_rel = Eigen::Vector3d::Zero();
};

/// E(q) and what it gives at the evaluated state `data` (forward kinematics must have run).
JointEulerRates jointEulerRates(const Model& model, const Data& data, const EulerJoint& joint);

}  // namespace kinviz
