#pragma once
// Whether a frame moves in the xy plane of I at one instant: its angular velocity and
// acceleration along z, its origin's velocity and acceleration in the plane, and its z axis
// along I's. Only then is an ICR (icr.hpp) the centre of the frame's motion; otherwise it is
// that of the motion's projection, and the instantaneous screw axis describes the motion.

#include "kinematics/multibody/data.hpp"

namespace kinviz {

/// Relative tolerance of the test: components off the plane at most 1e-9 (1 + magnitude).
inline constexpr double kPlanarMotionTolerance = 1e-9;

bool movesInThePlane(const NodeState& state);

}  // namespace kinviz
