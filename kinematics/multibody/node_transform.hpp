#pragma once
// The placement of a node N on its parent P at joint coordinate q, and how spatial vectors move
// between the two frames. Revolute: R_PN = R_placement Rot(axis, q), P_r_PN = r_placement.
// Prismatic: R_PN = R_placement, P_r_PN = r_placement + R_placement axis q. The joint's motion
// subspace S (in N's coordinates) is (axis, 0) for a revolute and (0, axis) for a prismatic joint.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kinematics/multibody/model.hpp"
#include "kinematics/spatial/spatial_vector.hpp"

namespace kinviz {

/// N's frame in P's: R_PN (a rotation) and P_r_PN (from P's origin to N's, in P).
struct NodeTransform {
  Eigen::Matrix3d R_PN = Eigen::Matrix3d::Identity();
  Eigen::Vector3d P_r_PN = Eigen::Vector3d::Zero();

  /// A motion given in P's coordinates (at P's origin) in N's coordinates (at N's origin):
  /// omega_N = R_PN^T omega_P, v_N = R_PN^T (v_P + omega_P x P_r_PN).
  Motion toChild(const Motion& m) const {
    return {R_PN.transpose() * m.angular(),
            R_PN.transpose() * (m.linear() + m.angular().cross(P_r_PN))};
  }
  /// A force given in N's coordinates (about N's origin) in P's (about P's origin):
  /// f_P = R_PN f_N, n_P = R_PN n_N + P_r_PN x f_P.
  Force toParent(const Force& f) const {
    const Eigen::Vector3d lin = R_PN * f.linear();
    return {R_PN * f.angular() + P_r_PN.cross(lin), lin};
  }
};

/// The placement of node n on its parent at coordinate value q.
NodeTransform nodeTransform(const Node& n, double q);

/// S qd: the joint's contribution to N's twist (zero for a fixed node).
inline Motion jointMotion(const Node& n, double qd) {
  if (n.joint == AxisJoint::Revolute) return {n.axis * qd, Eigen::Vector3d::Zero()};
  if (n.joint == AxisJoint::Prismatic) return {Eigen::Vector3d::Zero(), n.axis * qd};
  return {};
}

/// S^T f: the generalized force of the joint that the spatial force f (in N) transmits.
inline double jointForce(const Node& n, const Force& f) {
  if (n.joint == AxisJoint::Revolute) return n.axis.dot(f.angular());
  if (n.joint == AxisJoint::Prismatic) return n.axis.dot(f.linear());
  return 0.0;
}

}  // namespace kinviz
