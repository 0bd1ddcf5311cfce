#pragma once
// The centre of mass of the whole model from evaluated kinematic data:
//   m = sum m_i,  I_r_OC = sum m_i I_r_OCi / m,  I_v_C = sum m_i I_v_Ci / m.

#include <Eigen/Core>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// Total mass and the position, velocity and acceleration of the centre of mass, in I.
struct CentreOfMass {
  double mass = 0.0;                                 ///< m (kg); 0 if nothing has mass
  Eigen::Vector3d I_r_OC = Eigen::Vector3d::Zero();  ///< position (O if m = 0)
  Eigen::Vector3d I_v_C = Eigen::Vector3d::Zero();   ///< velocity
  Eigen::Vector3d I_a_C = Eigen::Vector3d::Zero();   ///< acceleration
};

/// The centre of mass at the state in data (needs data.nodes from forward kinematics).
CentreOfMass centreOfMass(const Model& model, const Data& data);

}  // namespace kinviz
