#pragma once
// Evaluation of a Model at time t into Data: coordinates with exact first and second time
// derivatives, then one forward pass over the nodes for poses, angular velocities and
// accelerations, and velocities and accelerations of each node's origin, all in I. Loop
// closures are solved by Newton's method with continuation along a fixed time grid; mobile
// bases are integrated with RK4 on a fixed step grid, so a state at time t does not depend on
// which times were evaluated before (frame ranges render byte-identical frames).

#include <Eigen/Geometry>
#include <stdexcept>
#include <vector>

#include "kinematics/jet.hpp"
#include "kinematics/model.hpp"

namespace kinviz {

/// Raised when a loop-closure constraint cannot be satisfied (e.g. a non-Grashof crank driven
/// past its limit); the message names the loop and the time.
class LoopError : public std::runtime_error {
 public:
  LoopError(const std::string& loop, double time, const std::string& why);
  const std::string& loop() const { return loop_; }
  double time() const { return time_; }

 private:
  std::string loop_;
  double time_;
};

/// Kinematic state of one node (its frame N) relative to I, everything expressed in I.
struct NodeState {
  Eigen::Matrix3d R_IN = Eigen::Matrix3d::Identity();
  Eigen::Vector3d I_r_ON = Eigen::Vector3d::Zero();      ///< position of N's origin
  Eigen::Vector3d I_omega_IN = Eigen::Vector3d::Zero();  ///< angular velocity
  Eigen::Vector3d I_alpha_IN = Eigen::Vector3d::Zero();  ///< angular acceleration
  Eigen::Vector3d I_v_N = Eigen::Vector3d::Zero();       ///< velocity of N's origin
  Eigen::Vector3d I_a_N = Eigen::Vector3d::Zero();       ///< acceleration of N's origin
};

/// Everything computed at one instant. Holds caches for continuation and integration.
struct Data {
  explicit Data(const Model& model);

  double time = 0.0;
  std::vector<Jet> q;  ///< per coordinate: value, rate, acceleration
  std::vector<NodeState> nodes;

  // Caches along the fixed time grids (see the file comment).
  struct BaseCache {
    long step = -1;  ///< grid index of `state`, -1: none
    Eigen::Matrix<double, 5, 1> state = Eigen::Matrix<double, 5, 1>::Zero();
  };
  std::vector<BaseCache> base_cache;
  long loop_step = -1;
  Eigen::VectorXd loop_solution;  ///< Solved coordinates at grid index loop_step
};

/// Evaluates the model at time t into data. Throws LoopError when a loop cannot close.
void evaluate(const Model& model, Data& data, double t);

/// Forward kinematics only, from data.q (used by the loop solver and by tests that set q).
void forwardKinematics(const Model& model, Data& data);

// ---------------------------------------------------------------------------------------------
// Queries on evaluated data (all expressed in I unless a rotation is applied by the caller)
// ---------------------------------------------------------------------------------------------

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

/// State of a named point of the model.
PointState pointState(const Model& model, const Data& data, int point);

/// Geometric Jacobian of the point F_r_FP of frame F with respect to the coordinates:
/// I_v_P = J * qdot (3 x coordinates).
Eigen::Matrix3Xd pointJacobian(const Model& model, const Data& data, int frame,
                               const Eigen::Vector3d& F_r_FP);

/// Geometric Jacobian of frame F: rows 0-2 angular (I_omega_IF), rows 3-5 linear (I_v of F's
/// origin), 6 x coordinates.
Eigen::Matrix<double, 6, Eigen::Dynamic> frameJacobian(const Model& model, const Data& data,
                                                       int frame);

}  // namespace kinviz
