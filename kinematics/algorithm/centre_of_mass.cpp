#include "kinematics/algorithm/centre_of_mass.hpp"

namespace kinviz {

CentreOfMass centreOfMass(const Model& model, const Data& data) {
  CentreOfMass com;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const SpatialInertia& I = model.nodes[i].inertia;
    if (I.mass() <= 0.0) continue;
    const NodeState& s = data.nodes[i];
    const Eigen::Vector3d r = s.R_IN * I.centreOfMass();
    const Eigen::Vector3d wxr = s.I_omega_IN.cross(r);
    com.mass += I.mass();
    com.I_r_OC += I.mass() * (s.I_r_ON + r);
    com.I_v_C += I.mass() * (s.I_v_N + wxr);
    com.I_a_C += I.mass() * (s.I_a_N + s.I_alpha_IN.cross(r) + s.I_omega_IN.cross(wxr));
  }
  if (com.mass > 0.0) {
    com.I_r_OC /= com.mass;
    com.I_v_C /= com.mass;
    com.I_a_C /= com.mass;
  }
  return com;
}

}  // namespace kinviz
