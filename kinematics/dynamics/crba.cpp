#include "kinematics/dynamics/crba.hpp"

#include <cassert>

#include "kinematics/multibody/node_transform.hpp"

namespace kinviz {

namespace {

// I^c S for a joint (a spatial force in the body's coordinates): for a revolute joint about a,
// (I_N a, a x h); for a prismatic one, (h x a, m a).
Force compositeTimesAxis(const Node& body, const OriginInertia& Ic) {
  if (body.joint == AxisJoint::Revolute) return {Ic.I * body.axis, body.axis.cross(Ic.h)};
  return {Ic.h.cross(body.axis), Ic.m * body.axis};
}

}  // namespace

const Eigen::MatrixXd& crba([[maybe_unused]] const Model& model, DynamicsData& data,
                            const Eigen::VectorXd& q) {
  assert(q.size() == Eigen::Index(model.coordinates.size()) && "q has one entry per coordinate");
  const std::size_t n = data.bodies.size();
  for (std::size_t i = 0; i < n; ++i) {
    data.X[i] = nodeTransform(data.bodies[i], q(data.bodies[i].coordinate));
    data.composite[i] = data.inertia[i];
  }
  data.M.setZero();
  for (std::size_t i = n; i-- > 0;) {
    const Node& body = data.bodies[i];
    if (body.parent >= 0) data.composite[i].addToParent(data.X[i], data.composite[body.parent]);
    Force F = compositeTimesAxis(body, data.composite[i]);
    const int ci = body.coordinate;
    data.M(ci, ci) = jointForce(body, F);
    for (int j = int(i); data.bodies[j].parent >= 0;) {
      F = data.X[j].toParent(F);
      j = data.bodies[j].parent;
      const Node& up = data.bodies[j];
      data.M(ci, up.coordinate) = data.M(up.coordinate, ci) = jointForce(up, F);
    }
  }
  return data.M;
}

}  // namespace kinviz
