#pragma once
// Forward dynamics of closed loops: the loop-closure constraints phi(q) = 0 (two points that
// coincide, in the chosen components of I) taken into the equations of motion with Lagrange
// multipliers. With f the dynamic coordinates (simulated and solved) and p the prescribed ones,
//
//   [ M_ff  J_f^T ] [ qdd_f  ]   [ tau_f - h_f ]
//   [ J_f   0     ] [ lambda ] = [ -gamma      ]
//
// J_f = d phi / d q_f (the point Jacobians of the loop ends), h_f the bias forces with the
// prescribed accelerations, and gamma = d^2 phi / dt^2 at qdd_f = 0, the exact velocity-product
// term Jdot qd (plus J_p qdd_p), from the loop ends' accelerations in closed form: no finite
// differences. -J_f^T lambda is the joint force the loop exerts.
//
// The integrator's truncation error lets phi and phidot drift; after every step the state is
// projected back onto the constraint manifold in the metric of the mass matrix (Newton's method
// on phi = 0 with the correction dq_f = -M^-1 J^T (J M^-1 J^T)^-1 phi, the smallest in
// dq^T M dq, then dqd_f = -M^-1 J^T (J M^-1 J^T)^-1 phidot, the velocity change of the impulse
// that closes the loop: it removes the constraint-violating part of the motion and no more of
// the kinetic energy), so the constraint residual stays at the solver tolerance however long
// the run.

#include <Eigen/Core>
#include <vector>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// The solution of one KKT system: accelerations and Lagrange multipliers.
struct KktSolution {
  Eigen::VectorXd qdd;     ///< accelerations of the system's coordinates
  Eigen::VectorXd lambda;  ///< one multiplier per constraint equation
};

/// Solves [M J^T; J 0] [qdd; lambda] = [rhs; -gamma] by full-pivoting LU. Throws
/// std::domain_error when the system is singular.
KktSolution solveKkt(const Eigen::MatrixXd& M, const Eigen::MatrixXd& J, const Eigen::VectorXd& rhs,
                     const Eigen::VectorXd& gamma);

/// The loop constraints of a model as functions of the dynamic coordinates.
class LoopDynamics {
 public:
  /// `dynamic`: indices into model.coordinates of the coordinates the dynamics move.
  LoopDynamics(const Model& model, std::vector<int> dynamic);

  /// Residual tolerance of the projection, |phi| and |phidot| (m, m/s).
  static constexpr double kTolerance = 1e-12;

  /// Evaluates the loops at the full state (q, qd, qdd of every coordinate; qdd of the dynamic
  /// ones should be zero for gamma): fills phi, phidot, gamma and J.
  void evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

  /// Solves the KKT system for qdd_f and lambda from M_ff, rhs = tau_f - h_f and the last
  /// evaluate() (gamma, J). Throws std::domain_error when the system is singular.
  Eigen::VectorXd accelerations(const Eigen::MatrixXd& M_ff, const Eigen::VectorXd& rhs);

  /// Projects the dynamic coordinates (q_f, qd_f) of the full vectors onto phi = 0, phidot = 0
  /// in the metric of M_ff (the mass matrix of the dynamic coordinates at q; Newton's method).
  /// Throws LoopError when it cannot (also when M_ff and the constraints leave a correction
  /// undetermined).
  void project(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, const Eigen::MatrixXd& M_ff);

  /// Assembles the mechanism at the start: the Solved coordinates close the loops with the
  /// others fixed (Newton's method from their initial guesses), and their rates make phidot = 0.
  void assemble(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd);

  Eigen::VectorXd phi;     ///< position residual (m)
  Eigen::VectorXd phidot;  ///< velocity residual (m/s)
  Eigen::VectorXd gamma;   ///< acceleration residual at the given qdd (m/s^2)
  Eigen::MatrixXd J;       ///< d phi / d q_f (equations x dynamic coordinates)
  Eigen::VectorXd lambda;  ///< multipliers of the last accelerations() call

 private:
  const Model& model_;
  std::vector<int> dynamic_;
  Data data_;
};

}  // namespace kinviz
