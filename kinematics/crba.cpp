#include "kinematics/crba.hpp"

#include <cassert>

#include "kinematics/node_transform.hpp"

namespace kinviz {

namespace {

// I^c S for a joint (a spatial force in the node's coordinates).
Force compositeTimesAxis(const Node& node, const SpatialInertia& Ic) {
  return node.joint == AxisJoint::Revolute ? Ic * Motion(node.axis, Eigen::Vector3d::Zero())
                                           : Ic * Motion(Eigen::Vector3d::Zero(), node.axis);
}

}  // namespace

const Eigen::MatrixXd& crba(const Model& model, DynamicsData& data, const Eigen::VectorXd& q) {
  assert(q.size() == Eigen::Index(model.coordinates.size()) && "q has one entry per coordinate");
  const std::size_t n = model.nodes.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Node& node = model.nodes[i];
    const bool moving = node.coordinate >= 0 && node.joint != AxisJoint::Fixed;
    data.X[i] = nodeTransform(node, moving ? q(node.coordinate) : 0.0);
    data.composite[i] = node.inertia;
  }
  data.M.setZero();
  for (std::size_t i = n; i-- > 0;) {
    const Node& node = model.nodes[i];
    if (node.parent >= 0)
      data.composite[node.parent] +=
          data.composite[i].expressedIn(data.X[i].R_PN, data.X[i].P_r_PN);
    if (node.coordinate < 0 || node.joint == AxisJoint::Fixed) continue;
    Force F = compositeTimesAxis(node, data.composite[i]);
    const int ci = node.coordinate;
    data.M(ci, ci) = jointForce(node, F);
    for (int j = int(i); model.nodes[j].parent >= 0;) {
      F = data.X[j].toParent(F);
      j = model.nodes[j].parent;
      const Node& up = model.nodes[j];
      if (up.coordinate < 0 || up.joint == AxisJoint::Fixed) continue;
      data.M(ci, up.coordinate) = data.M(up.coordinate, ci) = jointForce(up, F);
    }
  }
  return data.M;
}

}  // namespace kinviz
