#include "kinematics/dynamics/aba.hpp"

#include <cassert>
#include <stdexcept>

#include "kinematics/multibody/node_transform.hpp"

namespace kinviz {

namespace {

// U = I^A S for a joint.
Force articulatedTimesAxis(const Node& body, const ArticulatedInertia& IA) {
  if (body.joint == AxisJoint::Revolute)
    return {IA.angular * body.axis, IA.coupling.transpose() * body.axis};
  return {IA.coupling * body.axis, IA.linear * body.axis};
}

}  // namespace

const Eigen::VectorXd& aba(const Model& model, DynamicsData& data, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd, const Eigen::VectorXd& tau) {
  assert(q.size() == Eigen::Index(model.coordinates.size()) && "q has one entry per coordinate");
  const std::size_t n = data.bodies.size();
  const Motion v0;
  // Pass 1: twists, velocity-product accelerations, rigid-body inertias and bias forces.
  for (std::size_t i = 0; i < n; ++i) {
    const Node& body = data.bodies[i];
    data.X[i] = nodeTransform(body, q(body.coordinate));
    const Motion vj = jointMotion(body, qd(body.coordinate));
    data.v[i] = data.X[i].toChild(body.parent >= 0 ? data.v[body.parent] : v0) + vj;
    data.c[i] = cross(data.v[i], vj);
    data.articulated[i] = data.rigid_articulated[i];
    data.bias[i] = cross(data.v[i], data.inertia[i] * data.v[i]);
  }
  // Pass 2: articulated inertias and bias forces, leaves to root.
  for (std::size_t i = n; i-- > 0;) {
    const Node& body = data.bodies[i];
    ArticulatedInertia& Ia = data.articulated[i];
    data.U[i] = articulatedTimesAxis(body, Ia);
    data.D[i] = jointForce(body, data.U[i]);
    if (!(data.D[i] > 0.0))
      throw std::domain_error("joint coordinate '" + model.coordinates[body.coordinate].name +
                              "' moves no mass: forward dynamics needs mass beyond every joint");
    data.u[i] = tau(body.coordinate) - jointForce(body, data.bias[i]);
    if (body.parent < 0) continue;
    const double inv_D = 1.0 / data.D[i];
    Ia.subtractOuter(data.U[i], inv_D);
    const Force pa = data.bias[i] + Ia * data.c[i] + (data.u[i] * inv_D) * data.U[i];
    Ia.addToParent(data.X[i], data.articulated[body.parent]);
    data.bias[body.parent] += data.X[i].toParent(pa);
  }
  // Pass 3: accelerations, root to leaves; gravity as the base acceleration (0, -I_g).
  const Motion a0(Eigen::Vector3d::Zero(), -model.gravity);
  data.qdd.setZero();
  for (std::size_t i = 0; i < n; ++i) {
    const Node& body = data.bodies[i];
    data.a[i] = data.X[i].toChild(body.parent >= 0 ? data.a[body.parent] : a0) + data.c[i];
    const double qdd = (data.u[i] - dot(data.a[i], data.U[i])) / data.D[i];
    data.qdd(body.coordinate) = qdd;
    data.a[i] += jointMotion(body, qdd);
  }
  return data.qdd;
}

}  // namespace kinviz
