#pragma once
// Loop reactions in pictures (show.constraint_reactions, docs/scene-format.md): at each loop's
// closing joint, the force the loop exerts on the body of each end, as the evaluation computed it
// (Data::dynamics.reactions, from the KKT multipliers of
// kinematics/dynamics/loop_inverse_dynamics.hpp; nothing is solved here): F_a = -lambda on end a's
// body, F_b = +lambda on end b's body, both acting at the joint. Each is an arrow from the joint,
// |F| * force_scale long, labelled F_ji (the force of body j on body i, by the frames' labels:
// F_43 is the force of the rocker 4 on the coupler 3). `show.reaction_frames` keeps only the
// forces acting on the listed bodies. Only draw-list items.

#include <Eigen/Core>

#include "kinematics/multibody/data.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// Adds the reaction arrows and their labels of scene.show.dynamics at `data` to `list` (camera,
/// size and scale set), in `color` with labels haloed in `halo`; `lift` raises them towards the
/// viewer in planar pictures.
void addConstraintReactions(DrawList& list, const kinviz::Scene& scene, const Data& data,
                            const Color& color, const Color& halo, const Eigen::Vector3f& lift);

}  // namespace kinviz::render
