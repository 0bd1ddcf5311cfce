#include "kinematics/aba.hpp"

#include <cassert>
#include <stdexcept>

#include "kinematics/node_transform.hpp"

namespace kinviz {

namespace {

// U = I^A S for a joint.
Force articulatedTimesAxis(const Node& node, const ArticulatedInertia& IA) {
  if (node.joint == AxisJoint::Revolute)
    return {IA.angular * node.axis, IA.coupling.transpose() * node.axis};
  return {IA.coupling * node.axis, IA.linear * node.axis};
}

}  // namespace

const Eigen::VectorXd& aba(const Model& model, DynamicsData& data, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd, const Eigen::VectorXd& tau) {
  assert(q.size() == Eigen::Index(model.coordinates.size()) && "q has one entry per coordinate");
  const std::size_t n = model.nodes.size();
  const Motion v0;
  // Pass 1: twists, velocity-product accelerations, rigid-body inertias and bias forces.
  for (std::size_t i = 0; i < n; ++i) {
    const Node& node = model.nodes[i];
    const bool moving = node.coordinate >= 0 && node.joint != AxisJoint::Fixed;
    data.X[i] = nodeTransform(node, moving ? q(node.coordinate) : 0.0);
    const Motion& vp = node.parent >= 0 ? data.v[node.parent] : v0;
    data.v[i] = data.X[i].toChild(vp);
    data.c[i] = Motion();
    if (moving) {
      const Motion vj = jointMotion(node, qd(node.coordinate));
      data.v[i] += vj;
      data.c[i] = cross(data.v[i], vj);
    }
    data.articulated[i] = ArticulatedInertia::fromRigid(node.inertia);
    data.bias[i] = cross(data.v[i], node.inertia * data.v[i]);
  }
  // Pass 2: articulated inertias and bias forces, leaves to root.
  for (std::size_t i = n; i-- > 0;) {
    const Node& node = model.nodes[i];
    const bool moving = node.coordinate >= 0 && node.joint != AxisJoint::Fixed;
    ArticulatedInertia Ia = data.articulated[i];
    Force pa = data.bias[i];
    if (moving) {
      data.U[i] = articulatedTimesAxis(node, Ia);
      data.D[i] = jointForce(node, data.U[i]);
      if (!(data.D[i] > 0.0))
        throw std::domain_error("joint coordinate '" + model.coordinates[node.coordinate].name +
                                "' moves no mass: forward dynamics needs mass beyond every joint");
      data.u[i] = tau(node.coordinate) - jointForce(node, pa);
      const double inv_D = 1.0 / data.D[i];
      Ia.subtractOuter(data.U[i], inv_D);
      pa += Ia * data.c[i] + (data.u[i] * inv_D) * data.U[i];
    }
    if (node.parent >= 0) {
      Ia.addToParent(data.X[i], data.articulated[node.parent]);
      data.bias[node.parent] += data.X[i].toParent(pa);
    }
  }
  // Pass 3: accelerations, root to leaves; gravity as the base acceleration (0, -I_g).
  const Motion a0(Eigen::Vector3d::Zero(), -model.gravity);
  data.qdd.setZero();
  for (std::size_t i = 0; i < n; ++i) {
    const Node& node = model.nodes[i];
    const Motion& ap = node.parent >= 0 ? data.a[node.parent] : a0;
    data.a[i] = data.X[i].toChild(ap);
    if (node.coordinate < 0 || node.joint == AxisJoint::Fixed) continue;
    data.a[i] += data.c[i];
    const double qdd = (data.u[i] - dot(data.a[i], data.U[i])) / data.D[i];
    data.qdd(node.coordinate) = qdd;
    data.a[i] += jointMotion(node, qdd);
  }
  return data.qdd;
}

}  // namespace kinviz
