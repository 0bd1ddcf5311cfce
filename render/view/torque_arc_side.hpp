#pragma once
// Where a joint's torque arc goes: on the side of the joint away from what meets there (the
// links ending at the joint, the axes of a triad drawn at it, the grid's axis lines through it),
// so that the arc and its label do not lie on a link or an axis. Decided on the CPU from the
// evaluated state; render/view/dynamics_view.cpp gathers the directions, this file picks the side.
//
// The side is a free angle between two of those directions. In an animation it is chosen once
// for the whole render, as the framing is (render/framing/scene_framing.cpp): of the free angles,
// named by the direction they start from (counterclockwise about the axis), the one that is widest
// at its narrowest over the motion's samples; each frame then centres the arc in that same free
// angle as it is at that frame, so it never jumps to another one that is about as wide.

#include <Eigen/Core>
#include <vector>

namespace kinviz::render {

/// A direction a torque arc keeps away from, and the key of what it comes from (the same thing
/// has the same key at every instant of a motion: one end of a link, an axis of a triad, a grid
/// line).
struct BlockedDirection {
  Eigen::Vector3d direction;
  int key = 0;
};

/// The side an arc is centred on and the free angle it is in: the key of the blocked direction
/// that free angle starts from, counterclockwise about the axis (-1: nothing blocked).
struct ArcSide {
  Eigen::Vector3d direction;
  int gap = -1;
};

/// The unit direction, normal to the unit `axis`, on which a torque arc about `axis` is centred:
/// the middle of the widest angle between the `blocked` directions (each projected into the plane
/// normal to the axis; those along the axis are ignored). Without blocked directions: `up`
/// projected into that plane. Of equally wide angles (to 1e-9 rad), the one whose middle is
/// nearest `up`, then the one clockwise of it about the axis. With `keep_gap` the key of a
/// blocked direction: the middle of the free angle that starts from it instead.
ArcSide chooseArcSide(const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
                      const std::vector<BlockedDirection>& blocked, int keep_gap = -1);

/// chooseArcSide's direction for the directions alone (keyed by their place in the list).
Eigen::Vector3d torqueArcSide(const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
                              const std::vector<Eigen::Vector3d>& blocked);

/// A joint's torque arc at one instant of a motion: what chooseArcSide takes.
struct ArcInstant {
  Eigen::Vector3d axis, up;
  std::vector<BlockedDirection> blocked;
};

/// The free angle an animation keeps for one joint (the `keep_gap` of chooseArcSide): of the
/// free angles at the `instants`, named by the key they start from, the one whose narrowest
/// width over the instants is the widest (absent at an instant: width 0 there). Of equally wide
/// ones (1e-9 rad), the one whose middle is nearest up at the first instant, then the one
/// clockwise of it (chooseArcSide's rule among them). -1 when nothing is blocked at any instant.
int steadyArcGap(const std::vector<ArcInstant>& instants);

}  // namespace kinviz::render
