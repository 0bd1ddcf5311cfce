#include "kinematics/dynamics/dynamics_state.hpp"

#include <numeric>

#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/loop_inverse_dynamics.hpp"
#include "kinematics/dynamics/rnea.hpp"

namespace kinviz {

DynamicsState dynamicsState(const Model& m, const Data& data, DynamicsData& dd) {
  DynamicsState out;
  out.evaluated = true;
  if (!m.loops.empty()) {
    const LoopInverseDynamics r = loopInverseDynamics(m, data, dd);
    out.coordinates = r.independent;
    out.tau = r.tau;
    out.bias = r.bias;
    out.M = r.M;
    out.singular = r.singular;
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

void evaluateDynamics(const Model& model, Data& data) {
  if (!model.evaluate_dynamics || !model.hasInertia()) {
    data.dynamics = DynamicsState{};
    return;
  }
  DynamicsData scratch(model);
  data.dynamics = dynamicsState(model, data, scratch);
}

}  // namespace kinviz
