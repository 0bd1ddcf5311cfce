#pragma once
// The dynamics of a scene with loops at an evaluated state (q, qd, qdd of every coordinate, the
// loops closed): the constraint reactions and the equations of motion reduced to the
// independent coordinates.
//
// Coordinates split into the independent ones u (everything the loops do not solve: scripted and
// simulated) and the dependent ones v (MotionKind::Solved). With J = d phi / dq = [J_u J_v]
// (J_v square: the loops have as many equations as solved coordinates),
//
//   qd  = G ud,          G = [ 1 ; -J_v^-1 J_u ]
//   qdd = G udd + c,     c = [ 0 ; -J_v^-1 (Jdot qd) ]
//
// The reactions come from the KKT system of the solved coordinates with the independent
// accelerations known (those of the script, or of the simulation's own KKT solve):
//
//   [ M_vv  J_v^T ] [ qdd_v  ]   [ -d_v qd_v - h_v ]      h_v = RNEA(q, qd, (qdd_u, 0))_v
//   [ J_v   0     ] [ lambda ] = [ -gamma          ]      gamma = Jdot qd + J_u qdd_u
//
// solved by the same solveKkt as the simulation. The loop pushes the body of its end a with
// F_a = -lambda (the listed components of I; zero in the others) at the point a, and the body of
// end b with F_b = +lambda: the joint force of the loop is -J^T lambda = J_a^T F_a + J_b^T F_b.
//
// Reduced to u (Lagrange's equations in the independent coordinates, the loop's forces
// eliminated because J G = 0):
//
//   M_r = G^T M G,   h_r = G^T RNEA(q, qd, c),   tau_r = G^T (RNEA(q, qd, qdd) + D qd)
//
// tau_r = M_r udd + h_r + G^T D qd is the force each independent coordinate needs for the motion:
// the actuator's torque for a scripted coordinate, the applied force law for a simulated one. It
// equals [RNEA(q, qd, qdd) + D qd]_u + J_u^T lambda.

#include <Eigen/Core>
#include <vector>

#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// The reduced equations of motion and the loop reactions at one state.
struct LoopInverseDynamics {
  std::vector<int> independent;  ///< u: the coordinates not solved by the loops, model order
  std::vector<int> dependent;    ///< v: the Solved coordinates, model order
  Eigen::MatrixXd G;             ///< dq/du (all coordinates x independent)
  Eigen::VectorXd c;             ///< qdd at udd = 0 (all coordinates)
  Eigen::MatrixXd M;             ///< M_r = G^T M G (independent x independent)
  Eigen::VectorXd bias;          ///< h_r = G^T RNEA(q, qd, c)
  Eigen::VectorXd tau;           ///< tau_r = G^T (RNEA(q, qd, qdd) + D qd)
  Eigen::VectorXd lambda;        ///< KKT multipliers, one per loop equation (model.loops order)
  std::vector<Eigen::Vector3d> I_F_a;  ///< per loop: force on end a's body at point a, in I
  std::vector<Eigen::Vector3d> I_r_a;  ///< per loop: point a (where the forces act), in I
  bool singular = false;               ///< J_v singular (a dead point): everything else NaN
};

/// The independent coordinates of `model` (every one not Solved), in model order.
std::vector<int> independentCoordinates(const Model& model);

/// G and c (above) at (q, qd) of every coordinate; false when J_v is singular.
bool loopVelocityMap(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                     Eigen::MatrixXd& G, Eigen::VectorXd& c);

/// The reduced dynamics and reactions at the evaluated state `data` of a model with loops and
/// inertia. `scratch`: working memory of the same model.
LoopInverseDynamics loopInverseDynamics(const Model& model, const Data& data,
                                        DynamicsData& scratch);

}  // namespace kinviz
