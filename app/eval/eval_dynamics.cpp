#include "app/eval/eval_dynamics.hpp"

#include "kinematics/dynamics/dynamics_state.hpp"

namespace kinviz {

bool hasEvalDynamics(const Model& m) {
  return m.hasInertia();
}

std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data, DynamicsData& dd) {
  if (!hasEvalDynamics(m)) return std::nullopt;
  DynamicsAtT out;
  static_cast<DynamicsState&>(out) =
      data.dynamics.evaluated ? data.dynamics : dynamicsState(m, data, dd);
  out.energy = mechanicalEnergy(m, data);
  return out;
}

std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data) {
  if (!hasEvalDynamics(m)) return std::nullopt;
  DynamicsData dd(m);
  return dynamicsAt(m, data, dd);
}

}  // namespace kinviz
