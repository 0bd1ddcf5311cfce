#include "app/eval_dynamics.hpp"

#include <numeric>

#include "kinematics/crba.hpp"
#include "kinematics/loop_inverse_dynamics.hpp"
#include "kinematics/rnea.hpp"

namespace kinviz {

bool hasEvalDynamics(const Model& m) {
  return m.hasInertia();
}

std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data, DynamicsData& dd) {
  if (!hasEvalDynamics(m)) return std::nullopt;
  DynamicsAtT out;
  out.energy = mechanicalEnergy(m, data);
  if (!m.loops.empty()) {
    const LoopInverseDynamics r = loopInverseDynamics(m, data, dd);
    out.coordinates = r.independent;
    out.tau = r.tau;
    out.bias = r.bias;
    out.M = r.M;
    for (std::size_t l = 0; l < m.loops.size(); ++l)
      out.reactions.push_back({r.I_r_a[l], r.I_F_a[l]});
    return out;
  }
  const auto n = Eigen::Index(m.coordinates.size());
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    q(i) = data.q[std::size_t(i)].v;
    qd(i) = data.q[std::size_t(i)].d;
    qdd(i) = data.q[std::size_t(i)].dd;
  }
  out.coordinates.resize(m.coordinates.size());
  std::iota(out.coordinates.begin(), out.coordinates.end(), 0);
  out.tau = rnea(m, dd, q, qd, qdd);
  for (Eigen::Index i = 0; i < n; ++i) out.tau(i) += m.coordinates[std::size_t(i)].damping * qd(i);
  out.bias = biasForces(m, dd, q, qd);
  out.M = crba(m, dd, q);
  return out;
}

std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data) {
  if (!hasEvalDynamics(m)) return std::nullopt;
  DynamicsData dd(m);
  return dynamicsAt(m, data, dd);
}

}  // namespace kinviz
