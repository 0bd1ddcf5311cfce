#include "app/eval_dynamics.hpp"

#include "kinematics/crba.hpp"
#include "kinematics/rnea.hpp"

namespace kinviz {

bool hasEvalDynamics(const Model& m) {
  return m.hasInertia() && m.loops.empty();
}

std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data, DynamicsData& dd) {
  if (!hasEvalDynamics(m)) return std::nullopt;
  const auto n = Eigen::Index(m.coordinates.size());
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    q(i) = data.q[std::size_t(i)].v;
    qd(i) = data.q[std::size_t(i)].d;
    qdd(i) = data.q[std::size_t(i)].dd;
  }
  DynamicsAtT out;
  out.tau = rnea(m, dd, q, qd, qdd);
  for (Eigen::Index i = 0; i < n; ++i) out.tau(i) += m.coordinates[std::size_t(i)].damping * qd(i);
  out.bias = biasForces(m, dd, q, qd);
  out.M = crba(m, dd, q);
  out.energy = mechanicalEnergy(m, data);
  return out;
}

std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data) {
  if (!hasEvalDynamics(m)) return std::nullopt;
  DynamicsData dd(m);
  return dynamicsAt(m, data, dd);
}

}  // namespace kinviz
