#include "kinematics/momentum.hpp"

namespace kinviz {

Momentum momentum(const Model& model, const Data& data) {
  Momentum h;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const SpatialInertia& I = model.nodes[i].inertia;
    if (I.mass() <= 0.0) continue;
    const NodeState& s = data.nodes[i];
    const Eigen::Vector3d I_r_NC = s.R_IN * I.centreOfMass();
    const Eigen::Vector3d p = I.mass() * (s.I_v_N + s.I_omega_IN.cross(I_r_NC));
    const Eigen::Matrix3d I_I_C = s.R_IN * I.rotationalInertia() * s.R_IN.transpose();
    h.I_p += p;
    h.I_L_O += (s.I_r_ON + I_r_NC).cross(p) + I_I_C * s.I_omega_IN;
  }
  return h;
}

}  // namespace kinviz
