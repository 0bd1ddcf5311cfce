#pragma once
// Quadrotors in scenes: each QuadrotorSpec of the model is flown from its start state under the
// capped rotor thrusts of its law written in the scene (quadrotor_law.hpp), evaluated at every
// stage, integrated with RK4 (quadrotor.hpp) on the fixed grid t0 + k h of the model's
// simulation step and one partial step to t, like the simulated coordinates, so the state at t
// does not depend on which times were evaluated before. The flown frame's free-joint
// coordinates then carry the state: x, y, z the centre of mass with its exact velocity and
// acceleration (Newton), the three angles those of R_IB in the joint's Euler sequence with the
// rates and accelerations of B_omega and its Euler-equation rate (display only: the state is
// integrated as a unit quaternion, which has no singular attitude).

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// Sets every Flown coordinate of data.q at time t and data.quadrotors[i].thrust.
void flyQuadrotors(const Model& model, Data& data, double t);

/// The flown state of quadrotor i at time t (advances data.quadrotors[i]).
QuadrotorState quadrotorState(const Model& model, Data& data, int i, double t);

}  // namespace kinviz
