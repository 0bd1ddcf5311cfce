#pragma once
// The inputs of a quadrotor written in the scene (docs/dynamics.md, "Quadrotor inputs"): the
// total thrust u1 and the moment u2 = (u2x, u2y, u2z) about C in B, or the four rotor thrusts
// f1 ... f4, as expressions of t, the scene parameters, the quadrotor's state and named
// intermediate results (`let`), evaluated at the state of every integrator stage. Names:
//
//   the free joint's six coordinates   x, y, z of C in I, then the three angles of R_IB in the
//   (as the joint names them)          joint's Euler sequence (e.g. yaw, pitch, roll)
//   NAME_dot                           their rates: I_v_C, and the Euler-angle rates of B_omega
//   omega_x, omega_y, omega_z          B_omega_IB, the body angular velocity in B
//   R11 ... R33                        the entries of R_IB (row, column): z_B = (R13, R23, R33)
//   mass, gravity                      m (kg) and |I_g| (m/s^2) of the quadrotor's body
//   Ixx, Iyy, Izz                      the principal moments of I_C (kg m^2)
//   the `let` names                    each an expression of the names before it, in order
//
// Functions (exact, closed form):
//   dot(r), ddot(r)                    r'(t) and r''(t) of an expression r of t and the
//                                      parameters (or of `let` names that are such)
//   attitude_error(a, q1, q2, q3)      component a (x, y or z) of e_R = 1/2 (R_d^T R - R^T R_d)^v
//                                      in B, R = R_IB and R_d the rotation of the angles q1, q2, q3
//                                      in the joint's sequence: sin(angle) times the axis of
//                                      R^T R_d, never singular
//
// (u1, u2) become rotor thrusts by the inverse of the mixing matrix (quadrotor.hpp, unmix), then
// capped to what the rotors can give (capThrusts); the capped thrusts are flown and drawn.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "kinematics/motion/expression.hpp"
#include "kinematics/quadrotor/quadrotor.hpp"

namespace kinviz {

struct EulerSequence;

/// The compiled inputs of a quadrotor.
struct QuadrotorLaw {
  struct Definition {
    std::string name;
    Expression value;
    bool time_only = false;  ///< reads t and parameters (and time-only definitions) alone
  };
  std::vector<Definition> let;  ///< in order: each may read the ones before
  bool rotors = false;          ///< inputs are f1 ... f4; otherwise u1, u2x, u2y, u2z
  std::array<Expression, 4> inputs;
  std::array<int, 4> line{1, 1, 1, 1}, column{1, 1, 1, 1};  ///< where each input is written
};

/// The names and functions quadrotor inputs may use, with the free joint's coordinate names
/// (position first, then the angles in sequence order) and the definitions `let` so far.
ExpressionSymbols quadrotorSymbols(const std::array<std::string, 6>& coordinates,
                                   const std::vector<QuadrotorLaw::Definition>& let);

/// Evaluates a QuadrotorLaw at a state: the host of its names and functions (body, sequence and
/// law must outlive it).
class QuadrotorLawState final : public ExpressionHost {
 public:
  QuadrotorLawState(const QuadrotorBody& body, const EulerSequence& sequence,
                    const QuadrotorLaw& law);

  /// The rotor thrusts the law asks for at time t and state s (not capped), with inputs() the
  /// four expression values (u1, u2 or f); non-finite when an expression is.
  RotorThrusts demanded(double t, const QuadrotorState& s);
  const Eigen::Vector4d& inputs() const { return inputs_; }

  Jet variable(int slot) override;
  Jet call(int function, const Jet* args, int count) override;

 private:
  const Eigen::Vector3d& angles();
  const Eigen::Vector3d& rates();

  const QuadrotorBody& body_;
  const EulerSequence& sequence_;
  const QuadrotorLaw& law_;
  const QuadrotorState* state_ = nullptr;
  Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d angles_ = Eigen::Vector3d::Zero(), rates_ = Eigen::Vector3d::Zero();
  bool has_angles_ = false, has_rates_ = false;
  std::vector<Jet> let_;
  Eigen::Vector4d inputs_ = Eigen::Vector4d::Zero();
};

}  // namespace kinviz
