#pragma once
// The test oracle of conservation: linear and angular momentum of the model's bodies from
// evaluated kinematic data,
//   I_p = sum m_i I_v_Ci,
//   I_L_O = sum I_r_OCi x m_i I_v_Ci + (R_IN I_Ci R_IN^T) I_omega_i   (about O, the origin of I).

#include <Eigen/Core>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz::oracle {

/// Momentum of the whole model, in I.
struct Momentum {
  Eigen::Vector3d I_p = Eigen::Vector3d::Zero();    ///< linear momentum (kg m/s)
  Eigen::Vector3d I_L_O = Eigen::Vector3d::Zero();  ///< angular momentum about O (kg m^2/s)
};

/// The momentum at the state in data (needs data.nodes from forward kinematics).
inline Momentum momentum(const Model& model, const Data& data) {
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

}  // namespace kinviz::oracle
