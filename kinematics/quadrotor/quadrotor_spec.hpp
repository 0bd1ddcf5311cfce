#pragma once
// A quadrotor of a scene (kinematics/scene/scene_quadrotor.hpp): the frame whose free joint it
// flies, its body, start state and inputs (quadrotor_law.hpp), and the flight's cache in Data.

#include <array>
#include <string>

#include "kinematics/quadrotor/quadrotor.hpp"
#include "kinematics/quadrotor/quadrotor_law.hpp"

namespace kinviz {

/// A quadrotor of a scene: the frame whose free joint it flies (its six coordinates follow the
/// simulated state, the attitude as the joint's Euler angles), its body, start and inputs.
struct QuadrotorSpec {
  std::string frame_name;
  int frame = -1;
  std::array<int, 6> coordinates{};  ///< x, y, z, then the three angles in sequence order
  std::string sequence = "zyx";      ///< the joint's Euler sequence (EulerSequence::name())
  QuadrotorBody body;
  QuadrotorState initial;
  QuadrotorLaw law;
  int line = 1, column = 1;  ///< where it is written, for errors while evaluating
};

/// The flight's last grid state (Data's cache) and the thrusts at the last evaluated time.
struct QuadrotorCache {
  long step = -1;
  QuadrotorState state;
  RotorThrusts thrust = RotorThrusts::Zero();
};

}  // namespace kinviz
