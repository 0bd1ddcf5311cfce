#pragma once
// Evaluation of a Model at time t into Data: coordinates with exact first and second time
// derivatives, then one forward pass over the nodes for poses, angular velocities and
// accelerations, and velocities and accelerations of each node's origin, all in I. Loop
// closures are solved by Newton's method with continuation along a fixed time grid; mobile
// bases are integrated with RK4 on a fixed step grid, so a state at time t does not depend on
// which times were evaluated before (frame ranges render byte-identical frames).
//
// One algorithm per file, all reachable through this header:
//   data.hpp                the state at one instant (NodeState, Data)
//   coordinates.hpp         the coordinates' motion at t
//   mobile_bases.hpp        diff drive, bicycle and Ackermann integration
//   loop_closure.hpp        the constraint solve and its Jacobian (LoopError)
//   forward_kinematics.hpp  poses, angular velocity/acceleration, point velocity/acceleration
//   jacobians.hpp           geometric Jacobians of frames and points
//   dynamics_state.hpp      joint forces and loop reactions (Model::evaluate_dynamics only)

#include <Eigen/Geometry>
#include <stdexcept>
#include <vector>

#include "kinematics/motion/jet.hpp"
#include "kinematics/multibody/coordinates.hpp"
#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/multibody/jacobians.hpp"
#include "kinematics/multibody/loop_closure.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// Evaluates the model at time t into data (and data.dynamics when model.evaluate_dynamics).
/// Throws LoopError when a loop cannot close.
void evaluate(const Model& model, Data& data, double t);

}  // namespace kinviz
