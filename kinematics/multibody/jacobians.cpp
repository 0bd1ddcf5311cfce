#include "kinematics/multibody/jacobians.hpp"

#include <Eigen/Geometry>

#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz {

Eigen::Matrix<double, 6, Eigen::Dynamic> frameJacobian(const Model& model, const Data& data,
                                                       int frame) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J =
      Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, Eigen::Index(model.coordinates.size()));
  int node = model.frames[frame].node;
  if (node < 0) return J;
  const Eigen::Vector3d I_r_OF = data.nodes[node].I_r_ON;
  for (; node >= 0; node = model.nodes[node].parent) {
    const Node& n = model.nodes[node];
    if (n.coordinate < 0 || n.joint == AxisJoint::Fixed) continue;
    const Eigen::Matrix3d R_parent =
        n.parent >= 0 ? data.nodes[n.parent].R_IN : Eigen::Matrix3d::Identity();
    const Eigen::Vector3d I_axis = R_parent * n.R_placement * n.axis;
    if (n.joint == AxisJoint::Revolute) {
      J.block<3, 1>(0, n.coordinate) += I_axis;
      J.block<3, 1>(3, n.coordinate) += I_axis.cross(I_r_OF - data.nodes[node].I_r_ON);
    } else {
      J.block<3, 1>(3, n.coordinate) += I_axis;
    }
  }
  return J;
}

Eigen::Matrix3Xd pointJacobian(const Model& model, const Data& data, int frame,
                               const Eigen::Vector3d& F_r_FP) {
  const Eigen::Matrix<double, 6, Eigen::Dynamic> J = frameJacobian(model, data, frame);
  const Eigen::Vector3d I_r_FP = frameState(model, data, frame).R_IN * F_r_FP;
  Eigen::Matrix3Xd Jp = J.bottomRows<3>();
  for (Eigen::Index c = 0; c < J.cols(); ++c)
    Jp.col(c) += Eigen::Vector3d(J.block<3, 1>(0, c)).cross(I_r_FP);
  return Jp;
}

}  // namespace kinviz
