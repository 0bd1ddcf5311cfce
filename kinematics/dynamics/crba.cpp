#include "kinematics/dynamics/crba.hpp"

#include <cassert>

#include "kinematics/multibody/node_transform.hpp"

namespace kinviz {

namespace {

// I^c S for a joint (a spatial force in the body's coordinates).
Force compositeTimesAxis(const Node& body, const SpatialInertia& Ic) {
  return body.joint == AxisJoint::Revolute ? Ic * Motion(body.axis, Eigen::Vector3d::Zero())
                                           : Ic * Motion(Eigen::Vector3d::Zero(), body.axis);
}

}  // namespace

const Eigen::MatrixXd& crba([[maybe_unused]] const Model& model, DynamicsData& data,
                            const Eigen::VectorXd& q) {
  assert(q.size() == Eigen::Index(model.coordinates.size()) && "q has one entry per coordinate");
  const std::size_t n = data.bodies.size();
  for (std::size_t i = 0; i < n; ++i) {
    data.X[i] = nodeTransform(data.bodies[i], q(data.bodies[i].coordinate));
    data.composite[i] = data.bodies[i].inertia;
  }
  data.M.setZero();
  for (std::size_t i = n; i-- > 0;) {
    const Node& body = data.bodies[i];
    if (body.parent >= 0)
      data.composite[body.parent] +=
          data.composite[i].expressedIn(data.X[i].R_PN, data.X[i].P_r_PN);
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
