#pragma once
// The equations of motion of a tree (no loops) split into their terms at the evaluated state:
//   tau = M(q) qdd + C(q, qd) qd + G(q) + D qd
// M by the CRBA, G(q) = RNEA(q, 0, 0) (the forces that hold the model still against gravity),
// C(q, qd) qd = h(q, qd) - G(q) with h = RNEA(q, qd, 0) (Coriolis and centrifugal forces) and
// D qd the joint damping. tau itself is RNEA(q, qd, qdd) + D qd (dynamics_state.hpp), so the
// terms summing to it is a check of the split.

#include <Eigen/Core>

#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

struct DynamicsTerms {
  Eigen::MatrixXd M;
  Eigen::VectorXd qdd;    ///< the accelerations the terms are of
  Eigen::VectorXd M_qdd;  ///< M qdd
  Eigen::VectorXd C_qd;   ///< C(q, qd) qd
  Eigen::VectorXd G;      ///< G(q)
  Eigen::VectorXd D_qd;   ///< damping forces
  Eigen::VectorXd tau;    ///< RNEA(q, qd, qdd) + D qd
};

/// The terms at the evaluated state `data` of a model with inertia and without loops, indexed
/// like model.coordinates. `scratch`: working memory of the same model.
DynamicsTerms dynamicsTerms(const Model& model, const Data& data, DynamicsData& scratch);

}  // namespace kinviz
