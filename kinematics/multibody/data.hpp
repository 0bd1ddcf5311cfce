#pragma once
// The state of a Model at one instant (Pinocchio's model/data split): coordinates with their
// exact first and second time derivatives, the nodes' poses and motion, and the caches of the
// fixed time grids that loop closure and mobile bases step along.

#include <Eigen/Core>
#include <vector>

#include "kinematics/motion/jet.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// Kinematic state of one node (its frame N) relative to I, everything expressed in I.
struct NodeState {
  Eigen::Matrix3d R_IN = Eigen::Matrix3d::Identity();
  Eigen::Vector3d I_r_ON = Eigen::Vector3d::Zero();      ///< position of N's origin
  Eigen::Vector3d I_omega_IN = Eigen::Vector3d::Zero();  ///< angular velocity
  Eigen::Vector3d I_alpha_IN = Eigen::Vector3d::Zero();  ///< angular acceleration
  Eigen::Vector3d I_v_N = Eigen::Vector3d::Zero();       ///< velocity of N's origin
  Eigen::Vector3d I_a_N = Eigen::Vector3d::Zero();       ///< acceleration of N's origin
};

/// A loop's reaction at one instant: the force the loop exerts on the body of its end a, acting
/// at the point a (both in I); the body of end b gets -I_F_a there.
struct LoopReaction {
  Eigen::Vector3d I_r_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d I_F_a = Eigen::Vector3d::Zero();
};

/// The dynamics at one instant (kinematics/dynamics/dynamics_state.hpp): the joint forces the
/// motion needs, the equations of motion and the loops' reactions. evaluate() fills it when
/// model.evaluate_dynamics is set (the scene shows torques or reactions).
struct DynamicsState {
  bool evaluated = false;               ///< computed at this Data's time
  std::vector<int> coordinates;         ///< what tau, bias and M are indexed by (model order)
  Eigen::VectorXd tau;                  ///< the joint forces the motion needs (damping included)
  Eigen::VectorXd bias;                 ///< Coriolis, centrifugal and gravity forces
  Eigen::MatrixXd M;                    ///< mass matrix
  std::vector<LoopReaction> reactions;  ///< per model.loops (empty without loops)
  bool singular = false;  ///< the loops at a dead point: tau, bias, M and the forces are NaN
};

/// Everything computed at one instant. Holds caches for continuation and integration.
struct Data {
  explicit Data(const Model& model);

  double time = 0.0;
  std::vector<Jet> q;  ///< per coordinate: value, rate, acceleration
  std::vector<NodeState> nodes;
  DynamicsState dynamics;  ///< only when model.evaluate_dynamics (else evaluated is false)

  // Caches along the fixed time grids (see evaluate.hpp).
  struct BaseCache {
    long step = -1;  ///< grid index of `state`, -1: none
    /// x, y, theta and up to four wheel angles (mobile_bases.cpp)
    Eigen::Matrix<double, 7, 1> state = Eigen::Matrix<double, 7, 1>::Zero();
  };
  std::vector<BaseCache> base_cache;
  long loop_step = -1;
  Eigen::VectorXd loop_solution;  ///< Solved coordinates at grid index loop_step
  struct SimulationCache {
    long step = -1;         ///< grid index of q and qd, -1: none
    Eigen::VectorXd q, qd;  ///< the Simulated coordinates, in coordinate order
    /// The grid states at every kSimulationCheckpointSteps-th step integrated so far, q then qd
    /// of step j * kSimulationCheckpointSteps at [2 n j, 2 n (j + 1)) (simulation.hpp): an
    /// evaluation before `step` resumes from the nearest one before it, not from the start.
    std::vector<double> checkpoints;
  };
  SimulationCache simulation;
  std::vector<QuadrotorCache> quadrotors;  ///< per model.quadrotors
};

}  // namespace kinviz
