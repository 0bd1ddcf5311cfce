#pragma once
// The motion of the joint coordinates at time t: constants, expressions and keyframes with
// their exact derivatives, then the linked coordinates that follow a mobile base's signal or
// another coordinate. Solved coordinates are the loop solver's (loop_closure.hpp).

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// Sets every coordinate of data.q to its motion at time t except the Solved ones (left as
/// they are); advances the mobile bases' caches. Throws EvaluationError (scene.hpp) at the
/// motion's place when a coordinate is not finite at t, or when t is beyond a mobile base's
/// limit (mobile_bases.hpp).
void evaluateCoordinates(const Model& model, Data& data, double t);

}  // namespace kinviz
