#pragma once
// Linear and angular momentum of the model's bodies from evaluated kinematic data:
//   I_p = sum m_i I_v_Ci,
//   I_L_O = sum I_r_OCi x m_i I_v_Ci + (R_IN I_Ci R_IN^T) I_omega_i   (about O, the origin of I).

#include <Eigen/Core>

#include "kinematics/evaluate.hpp"
#include "kinematics/model.hpp"

namespace kinviz {

/// Momentum of the whole model, in I.
struct Momentum {
  Eigen::Vector3d I_p = Eigen::Vector3d::Zero();    ///< linear momentum (kg m/s)
  Eigen::Vector3d I_L_O = Eigen::Vector3d::Zero();  ///< angular momentum about O (kg m^2/s)
};

/// The momentum at the state in data (needs data.nodes from forward kinematics).
Momentum momentum(const Model& model, const Data& data);

}  // namespace kinviz
