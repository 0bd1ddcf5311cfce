#pragma once
// Where a joint's torque arc goes: on the side of the joint away from what meets there (the
// links ending at the joint, the axes of a triad drawn at it, the grid's axis lines through it),
// so that the arc and its label do not lie on a link or an axis. Decided on the CPU from the
// evaluated state; render/dynamics_view.cpp gathers the directions, this file picks the side.

#include <Eigen/Core>
#include <vector>

namespace kinviz::render {

/// The unit direction, normal to the unit `axis`, on which a torque arc about `axis` is centred:
/// the middle of the widest angle between the `blocked` directions (each projected into the plane
/// normal to the axis; those along the axis are ignored). Without blocked directions: `up`
/// projected into that plane. Of equally wide angles (to 1e-9 rad), the one whose middle is
/// nearest `up`, then the one clockwise of it about the axis.
Eigen::Vector3d torqueArcSide(const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
                              const std::vector<Eigen::Vector3d>& blocked);

}  // namespace kinviz::render
