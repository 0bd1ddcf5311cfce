#include "kinematics/multibody/evaluate.hpp"

#include "kinematics/dynamics/dynamics_state.hpp"
#include "kinematics/dynamics/simulation.hpp"

namespace kinviz {

Data::Data(const Model& model)
    : q(model.coordinates.size()),
      nodes(model.nodes.size()),
      base_cache(model.bases.size()),
      quadrotors(model.quadrotors.size()) {}

void evaluate(const Model& model, Data& data, double t) {
  data.time = t;
  // Simulated scenes with loops: the dynamics move the solved coordinates too (loop_dynamics).
  if (!model.loops.empty() && !hasSimulation(model)) {
    closeLoops(model, data, t);  // leaves every coordinate at time t
  } else {
    evaluateCoordinates(model, data, t);
  }
  forwardKinematics(model, data);
  evaluateDynamics(model, data);  // when the scene shows torques or reactions
}

}  // namespace kinviz
