#pragma once
// Kinetic and potential energy of the model's bodies from evaluated kinematic data (Data after
// evaluate or forwardKinematics), summed over the bodies i with mass m_i, centre of mass C_i and
// rotational inertia I_Ci:
//   T = sum 1/2 m_i |I_v_Ci|^2 + 1/2 I_omega_i^T (R_IN I_Ci R_IN^T) I_omega_i,
//   V = -sum m_i I_g . I_r_OCi     (zero at the origin O of I).

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// T, V and E = T + V of the model at one instant.
struct Energy {
  double kinetic = 0.0;    ///< T (J)
  double potential = 0.0;  ///< V (J), gravity only
  double total() const { return kinetic + potential; }
};

/// The energy at the state in data (needs data.nodes from forward kinematics).
Energy mechanicalEnergy(const Model& model, const Data& data);

}  // namespace kinviz
