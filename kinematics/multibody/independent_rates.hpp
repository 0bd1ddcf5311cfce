#pragma once
// The rates of all joint coordinates as a linear map of the independent ones, qdot = S qdot_i,
// at an evaluated state. Independent: every coordinate that is neither Solved (an unknown of the
// loops) nor Linked to another coordinate (a coordinate that follows a mobile base's signal is
// independent: its rate is the signal's). Linked rows are the source's row times the link's
// scale; Solved rows close the loops' velocity equations, J_s qdot_s = -J_o qdot_o, solved as
// loop_closure.cpp solves them. A geometric Jacobian times S is the Jacobian with respect to the
// independent coordinates' rates.

#include <Eigen/Core>
#include <vector>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

struct IndependentRates {
  std::vector<int> independent;  ///< coordinate indices, in the order of model.coordinates
  Eigen::MatrixXd S;             ///< coordinates x independent
};

/// Whether coordinate c is independent (see the file comment).
bool isIndependentCoordinate(const Model& model, int c);

/// S at the evaluated state `data` (forward kinematics must have run).
IndependentRates independentRates(const Model& model, const Data& data);

}  // namespace kinviz
