#include "kinematics/multibody/node_transform.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace kinviz {

NodeTransform nodeTransform(const Node& n, double q) {
  NodeTransform X;
  X.P_r_PN = n.r_placement;
  const Eigen::Matrix3d& P = n.R_placement;
  if (n.joint == AxisJoint::Revolute) {
    // R_PN = R_placement Rot(axis, q). About a coordinate axis, Rot turns two of the placement's
    // columns into each other: (P Rot_z).col(0) = c P.col(0) + s P.col(1), and so on.
    const double c = std::cos(q), s = std::sin(q);
    const Eigen::Vector3d& a = n.axis;
    if (a.x() == 0.0 && a.y() == 0.0 && a.z() == 1.0) {
      X.R_PN.col(0) = c * P.col(0) + s * P.col(1);
      X.R_PN.col(1) = c * P.col(1) - s * P.col(0);
      X.R_PN.col(2) = P.col(2);
    } else if (a.x() == 1.0 && a.y() == 0.0 && a.z() == 0.0) {
      X.R_PN.col(0) = P.col(0);
      X.R_PN.col(1) = c * P.col(1) + s * P.col(2);
      X.R_PN.col(2) = c * P.col(2) - s * P.col(1);
    } else if (a.x() == 0.0 && a.y() == 1.0 && a.z() == 0.0) {
      X.R_PN.col(0) = c * P.col(0) - s * P.col(2);
      X.R_PN.col(1) = P.col(1);
      X.R_PN.col(2) = c * P.col(2) + s * P.col(0);
    } else {
      X.R_PN.noalias() = P * Eigen::AngleAxisd(q, a).toRotationMatrix();
    }
  } else {
    X.R_PN = P;
    if (n.joint == AxisJoint::Prismatic) X.P_r_PN.noalias() += P * (n.axis * q);
  }
  return X;
}

}  // namespace kinviz
