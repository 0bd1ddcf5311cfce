#include "kinematics/algorithm/energy.hpp"

namespace kinviz {

Energy mechanicalEnergy(const Model& model, const Data& data) {
  Energy e;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const SpatialInertia& I = model.nodes[i].inertia;
    if (I.mass() <= 0.0) continue;
    const NodeState& s = data.nodes[i];
    const Eigen::Vector3d I_r_NC = s.R_IN * I.centreOfMass();
    const Eigen::Vector3d I_v_C = s.I_v_N + s.I_omega_IN.cross(I_r_NC);
    const Eigen::Vector3d N_omega = s.R_IN.transpose() * s.I_omega_IN;
    e.kinetic +=
        0.5 * I.mass() * I_v_C.squaredNorm() + 0.5 * N_omega.dot(I.rotationalInertia() * N_omega);
    e.potential -= I.mass() * model.gravity.dot(s.I_r_ON + I_r_NC);
  }
  return e;
}

}  // namespace kinviz
