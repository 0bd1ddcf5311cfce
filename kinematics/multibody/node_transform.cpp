#include "kinematics/multibody/node_transform.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace kinviz {

namespace {

// Rot(axis, q); about a coordinate axis without Rodrigues' products.
Eigen::Matrix3d axisRotation(const Eigen::Vector3d& axis, double q) {
  const double c = std::cos(q), s = std::sin(q);
  Eigen::Matrix3d R;
  if (axis == Eigen::Vector3d::UnitZ()) {
    R << c, -s, 0, s, c, 0, 0, 0, 1;
  } else if (axis == Eigen::Vector3d::UnitX()) {
    R << 1, 0, 0, 0, c, -s, 0, s, c;
  } else if (axis == Eigen::Vector3d::UnitY()) {
    R << c, 0, s, 0, 1, 0, -s, 0, c;
  } else {
    R = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  }
  return R;
}

}  // namespace

NodeTransform nodeTransform(const Node& n, double q) {
  NodeTransform X;
  X.P_r_PN = n.r_placement;
  const bool placed = n.R_placement != Eigen::Matrix3d::Identity();
  if (n.joint == AxisJoint::Revolute) {
    const Eigen::Matrix3d R = axisRotation(n.axis, q);
    X.R_PN = placed ? Eigen::Matrix3d(n.R_placement * R) : R;
  } else {
    X.R_PN = n.R_placement;
    if (n.joint == AxisJoint::Prismatic) X.P_r_PN += n.R_placement * (n.axis * q);
  }
  return X;
}

}  // namespace kinviz
