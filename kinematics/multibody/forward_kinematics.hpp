#pragma once
// Forward kinematics: one pass over the nodes, parents before children, from the coordinates
// data.q to every node's pose, angular velocity and acceleration, and the velocity and
// acceleration of its origin, all in I, in closed form. Points fixed to a frame follow from it.

#include <Eigen/Core>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// Forward kinematics only, from data.q (used by the loop solver and by tests that set q).
void forwardKinematics(const Model& model, Data& data);

/// State of a frame (index into model.frames); the inertial frame has the identity state.
NodeState frameState(const Model& model, const Data& data, int frame);

/// Position, velocity and acceleration of a point fixed to a frame, in I.
struct PointState {
  Eigen::Vector3d I_r_OP = Eigen::Vector3d::Zero();
  Eigen::Vector3d I_v_P = Eigen::Vector3d::Zero();
  Eigen::Vector3d I_a_P = Eigen::Vector3d::Zero();
};

/// State of the point F_r_FP fixed to frame F: v_P = v_F + omega x r_FP,
/// a_P = a_F + alpha x r_FP + omega x (omega x r_FP).
PointState pointState(const Model& model, const Data& data, int frame,
                      const Eigen::Vector3d& F_r_FP);

/// Where a point of the model is at this instant, in its frame's coordinates: its fixed
/// position, or for a point located on another node (a rolling contact) that place seen from
/// the frame.
Eigen::Vector3d pointInFrame(const Model& model, const Data& data, int point);

/// State of a point of the model: the frame's material point at pointInFrame.
PointState pointState(const Model& model, const Data& data, int point);

}  // namespace kinviz
