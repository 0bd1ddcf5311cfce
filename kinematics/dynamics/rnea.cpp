#include "kinematics/dynamics/rnea.hpp"

#include <cassert>

#include "kinematics/multibody/node_transform.hpp"

namespace kinviz {

namespace {

// The recursion over the bodies; qd or qdd may be null (zero).
const Eigen::VectorXd& newtonEuler(const Model& model, DynamicsData& data, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd* qd, const Eigen::VectorXd* qdd) {
  assert(q.size() == Eigen::Index(model.coordinates.size()) && "q has one entry per coordinate");
  // Gravity enters as an upward acceleration of the inertial frame: a_0 = (0, -I_g).
  const Motion a0(Eigen::Vector3d::Zero(), -model.gravity);
  const Motion v0;
  const std::size_t n = data.bodies.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Node& body = data.bodies[i];
    const int k = body.coordinate;
    data.X[i] = nodeTransform(body, q(k));
    const NodeTransform& X = data.X[i];
    data.v[i] = X.toChild(body.parent >= 0 ? data.v[body.parent] : v0);
    data.a[i] = X.toChild(body.parent >= 0 ? data.a[body.parent] : a0);
    if (qd) {
      const Motion vj = jointMotion(body, (*qd)(k));
      data.v[i] += vj;
      data.a[i] += cross(data.v[i], vj);
    }
    if (qdd) data.a[i] += jointMotion(body, (*qdd)(k));
    const OriginInertia& I = data.inertia[i];
    data.f[i] = I * data.a[i];
    if (qd) data.f[i] += cross(data.v[i], I * data.v[i]);
  }
  data.tau.setZero();
  for (std::size_t i = n; i-- > 0;) {
    const Node& body = data.bodies[i];
    data.tau(body.coordinate) = jointForce(body, data.f[i]);
    if (body.parent >= 0) data.f[body.parent] += data.X[i].toParent(data.f[i]);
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
