#include "kinematics/rnea.hpp"

#include <cassert>

#include "kinematics/node_transform.hpp"

namespace kinviz {

namespace {

// The recursion; qd or qdd may be null (zero).
const Eigen::VectorXd& newtonEuler(const Model& model, DynamicsData& data, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd* qd, const Eigen::VectorXd* qdd) {
  assert(q.size() == Eigen::Index(model.coordinates.size()) && "q has one entry per coordinate");
  // Gravity enters as an upward acceleration of the inertial frame: a_0 = (0, -I_g).
  const Motion a0(Eigen::Vector3d::Zero(), -model.gravity);
  const Motion v0;
  const std::size_t n = model.nodes.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Node& node = model.nodes[i];
    const int k = node.coordinate;
    const bool moving = k >= 0 && node.joint != AxisJoint::Fixed;
    data.X[i] = nodeTransform(node, moving ? q(k) : 0.0);
    const NodeTransform& X = data.X[i];
    const Motion& vp = node.parent >= 0 ? data.v[node.parent] : v0;
    const Motion& ap = node.parent >= 0 ? data.a[node.parent] : a0;
    data.v[i] = X.toChild(vp);
    data.a[i] = X.toChild(ap);
    if (moving) {
      if (qd) {
        const Motion vj = jointMotion(node, (*qd)(k));
        data.v[i] += vj;
        data.a[i] += cross(data.v[i], vj);
      }
      if (qdd) data.a[i] += jointMotion(node, (*qdd)(k));
    }
    const SpatialInertia& I = node.inertia;
    data.f[i] = I * data.a[i];
    if (qd) data.f[i] += cross(data.v[i], I * data.v[i]);
  }
  data.tau.setZero();
  for (std::size_t i = n; i-- > 0;) {
    const Node& node = model.nodes[i];
    if (node.coordinate >= 0 && node.joint != AxisJoint::Fixed)
      data.tau(node.coordinate) = jointForce(node, data.f[i]);
    if (node.parent >= 0) data.f[node.parent] += data.X[i].toParent(data.f[i]);
  }
  return data.tau;
}

}  // namespace

const Eigen::VectorXd& rnea(const Model& model, DynamicsData& data, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  return newtonEuler(model, data, q, &qd, &qdd);
}

const Eigen::VectorXd& biasForces(const Model& model, DynamicsData& data, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd) {
  return newtonEuler(model, data, q, &qd, nullptr);
}

const Eigen::VectorXd& gravityForces(const Model& model, DynamicsData& data,
                                     const Eigen::VectorXd& q) {
  return newtonEuler(model, data, q, nullptr, nullptr);
}

}  // namespace kinviz
