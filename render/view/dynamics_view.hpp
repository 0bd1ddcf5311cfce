#pragma once
// The dynamics layer of a picture (scene.show.dynamics, docs/scene-format.md "What the pictures
// show"), at the evaluated state:
//   - joint torques: a curved arrow about each chosen revolute joint's axis, centred on the side
//     of the joint away from the links and axes meeting there (torque_arc_side.hpp; in the same
//     free angle for a whole render, chosen once like the framing), turning the
//     way the torque turns (right hand about the axis) with a sweep of |tau| * torque_scale radians
//     (at most 1.8 pi), labelled tau_i (i: the coordinate's number, 1-based); a prismatic joint's
//     force is a straight arrow along its axis, tau * torque_scale long. tau is the evaluation's
//     (Data::dynamics, kinematics/dynamics/dynamics_state.hpp): RNEA(q, qd, qdd) + d qd, the joint
//     force the motion needs (inverse dynamics); for a simulated coordinate, its applied force law.
//   - gravity forces: m_i g (i: the place in the gravity_forces list) as an arrow from the
//     frame's centre of mass, m g * force_scale long, with a small centre-of-mass marker there.
//   - the centre of mass C of the whole mechanism as the textbook quartered disc.
//   - loop reactions at the closing joints (constraint_reactions_view.hpp).
// In scenes with loops the torques are those of the independent coordinates from the reduced
// equations (kinematics/dynamics/loop_inverse_dynamics.hpp): what each actuator (or force law)
// supplies, the loop's forces included; the solved coordinates' joints are passive and draw none.
// Only draw-list items; nothing here evaluates the kinematics or the dynamics: the torques and
// reactions come computed in the Data (evaluate() fills them when the scene shows them).

#include <string>
#include <utility>
#include <vector>

#include "kinematics/multibody/data.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// Colours of the dynamics layer.
struct DynamicsColors {
  Color torque, force, centre_of_mass, background, halo, reaction;
};

/// The dynamics layer's colours for a light or a dark picture.
DynamicsColors dynamicsColors(bool dark);

/// Adds the dynamics items of scene.show.dynamics at the state `data` to `list` (whose camera,
/// size and scale are set). `lift` raises everything towards the viewer in planar pictures.
/// `torque_gaps`: per show.torques entry, the free angle its arc keeps (steadyTorqueGaps; -1 or
/// none: the widest at this state).
void addDynamics(DrawList& list, const kinviz::Scene& scene, const Data& data, bool dark,
                 float lift, const std::vector<int>& torque_gaps = {});

/// Per show.torques entry, the free angle beside its joint that a render keeps for the torque's
/// arc over the whole motion (torque_arc_side.hpp, steadyArcGap over `instants` seen by `camera`
/// in a picture `height` px high at print `scale`); -1 for a joint without an arc.
std::vector<int> steadyTorqueGaps(const kinviz::Scene& scene,
                                  const std::vector<const Data*>& instants, const Camera& camera,
                                  int height, float scale);

/// Legend entries ("joint torque", "gravity force", "centre of mass") for what addDynamics drew.
void addDynamicsLegend(const DrawList& list, bool dark,
                       std::vector<std::pair<std::string, Color>>& entries);

}  // namespace kinviz::render
