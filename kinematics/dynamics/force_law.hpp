#pragma once
// Joint force laws of simulated coordinates: expressions of t, of every coordinate q_i (by its
// name) and its rate q̇_i (NAME_dot), and of the model's dynamics at that state, e.g.
//   "-kp*(theta1 - ref) - kd*theta1_dot + gravity(theta1)"
// Built-in functions (c, k coordinate names; s the simulated coordinates, in model order):
//   gravity(c)            g_c(q) = RNEA(q, 0, 0)_c: the force that holds the model against gravity
//   bias(c)               h_c(q, q̇) = RNEA(q, q̇, 0)_c: Coriolis, centrifugal and gravity forces
//   mass(c, k)            M_ck(q), the mass-matrix entry (CRBA)
//   mass_times(c, u...)   sum over k in s of M_ck(q) u_k: one u per simulated coordinate
//   computed_torque(c, kp, kd, r...)   with one reference r_k(t) per simulated coordinate,
//                         tau_c = RNEA(q, q̇, q̈*)_c, q̈*_k = r̈_k + kd (ṙ_k - q̇_k) + kp (r_k - q_k)
//                         for k in s and the scripted accelerations for the other coordinates
//                         (all simulated: M(q) q̈* + h(q, q̇)); ṙ and r̈ are exact (the
//                         references may read t and parameters only)
// All are evaluated exactly at the state given to ForceLawState::set (each integrator stage).
//
// In scenes with loops the same functions are those of the equations reduced to the independent
// coordinates u (every coordinate the loops do not solve; loop_inverse_dynamics.hpp): with
// qd = G ud and qdd = G udd + c,
//   gravity(c) = [G^T g(q)]_c,  bias(c) = [G^T RNEA(q, q̇, c)]_c,  mass(c, k) = [G^T M G]_ck,
//   mass_times(c, u...) = sum over k in s of [G^T M G]_ck u_k,
//   computed_torque(c, ...) = [G^T RNEA(q, q̇, G q̈* + c)]_c   (q̈* over u as above),
// so the loop's forces are included (J G = 0 removes them) and computed torque again gives
// ë + kd ė + kp e = 0 for every simulated coordinate. Their coordinate arguments must then be
// independent: a coordinate the loops solve is an error at its place in the expression.

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/motion/expression.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// The suffix that names a coordinate's rate q̇ in force laws ("theta1_dot").
inline constexpr std::string_view kRateSuffix = "_dot";

/// Compiles a force law of `model`'s coordinates (all of them must exist and their kinds be
/// final); throws ExpressionError (column inside the text) on any error.
Expression compileForceLaw(std::string_view text, const Model& model,
                           const ParameterLookup& parameters,
                           const std::vector<std::string>& parameterNames);

/// The state force laws are evaluated in, and the host of their names and functions. The
/// dynamics terms are computed once per state, when first asked for.
class ForceLawState final : public ExpressionHost {
 public:
  explicit ForceLawState(const Model& model);

  /// The state of every coordinate, indexed like model.coordinates; qdd holds the scripted
  /// accelerations (the simulated coordinates' entries are ignored).
  void set(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

  /// The force law `law` at time t in the current state.
  double force(const Expression& law, double t) { return law.evaluate(t, *this).v; }

  Jet variable(int slot) override;
  Jet call(int function, const Jet* args, int count) override;

 private:
  const Eigen::VectorXd& gravity();
  const Eigen::VectorXd& bias();
  const Eigen::MatrixXd& mass();
  const Eigen::VectorXd& scriptedBias();
  bool reduce();  // G_ and c_ at the state (loops only); false at a dead point
  double reduced(const Eigen::VectorXd& tau, int c);  // [G^T tau]_c
  double reducedMass(int c, int k);                   // [G^T M G]_ck

  const Model& model_;
  DynamicsData data_;
  std::vector<int> simulated_;
  Eigen::VectorXd q_, qd_, qdd_;
  Eigen::VectorXd g_, h_, p_;
  Eigen::MatrixXd M_;
  bool has_g_ = false, has_h_ = false, has_M_ = false, has_p_ = false;
  // With loops: position of each coordinate among the independent ones (-1: solved), G, c and
  // the reduced mass matrix.
  bool loops_ = false;
  std::vector<int> independent_at_;
  Eigen::MatrixXd G_, Mr_;
  Eigen::VectorXd c_;
  bool has_G_ = false, has_Mr_ = false, dead_ = false;
};

}  // namespace kinviz
