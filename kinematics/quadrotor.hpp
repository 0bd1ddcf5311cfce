#pragma once
// Quadrotor dynamics (the seed's flying robots): one rigid body B of mass m and rotational
// inertia I_C about its centre of mass C (B's origin), four rotors at distance L from C on the
// body axes x_B, y_B, -x_B, -y_B, each pushing along z_B with thrust f_i and resisting its own
// spin with the drag torque -+ gamma f_i about z_B (rotors 1 and 3 spin one way, 2 and 4 the
// other). With u1 the total thrust and u2 the moment about C in B,
//
//   u1 = f1 + f2 + f3 + f4,    u2 = [ L (f2 - f4),  L (f3 - f1),  gamma (f1 - f2 + f3 - f4) ],
//
// Newton's and Euler's laws in I and in B are
//
//   m I_a_C = m I_g + R_IB (0, 0, u1),      I_C B_omegadot + B_omega x I_C B_omega = u2,
//
// and the attitude moves by qdot = 1/2 q (0, B_omega) on the unit quaternion q of R_IB, which
// has no singular attitude (Euler angles are only derived from it for display).
//
// The controller (Lee, Leok and McClamroch's geometric tracking control on SO(3), as in Kumar's
// course): from the desired position r_d(t) with its exact rate and acceleration (motion
// expressions) and yaw psi_d(t),
//
//   F   = m (-k_x e_r - k_v e_v + rdd_d - I_g),    u1 = F . z_B,
//   z_d = F / |F|, x_d from psi_d, R_d = [x_d, z_d x x_d, z_d] (orthonormalized),
//   e_R = 1/2 vee(R_d^T R - R^T R_d),   e_w = B_omega - R^T R_d omega_d,
//   u2  = I_C (-k_R e_R - k_w e_w + R^T R_d omegadot_d) + B_omega x I_C B_omega,
//
// then the rotor thrusts from (u1, u2) by inverting the mixing matrix, each clamped to >= 0
// (rotors only push). The gains are squared and doubled natural frequencies (k_x = wn^2, ...), so
// they do not depend on the mass and inertia. A flip replaces R_d during [start, start + T] by a
// full turn about x_d, R_d = R_d0 Rx(2 pi s), s the quintic smooth step, with its rate and
// acceleration fed forward; the position loop then only sets the collective thrust, never below
// `flip_thrust` m |g|.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>

#include <string>

#include "kinematics/expression.hpp"

namespace kinviz {

/// The body and its rotors.
struct QuadrotorBody {
  double mass = 0.5;                                                               ///< m (kg)
  Eigen::Matrix3d inertia = Eigen::Vector3d(2.3e-3, 2.3e-3, 4.0e-3).asDiagonal();  ///< I_C, in B
  double arm = 0.3;                          ///< L: from C to each rotor (m)
  double drag = 0.02;                        ///< gamma: drag torque per unit thrust, k_M / k_F (m)
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< I_g
};

/// The flying state: everything in I except the angular velocity, in B.
struct QuadrotorState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();            ///< I_r_OC
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();            ///< I_v_C
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< R_IB
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();               ///< B_omega_IB
};

/// Rates of the state: the Newton-Euler accelerations.
struct QuadrotorAccelerations {
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< I_a_C
  Eigen::Vector3d omega_dot = Eigen::Vector3d::Zero();     ///< d/dt of B_omega's components
};

/// Rotor thrusts f1..f4 (N), along z_B.
using RotorThrusts = Eigen::Vector4d;

/// u1 (total thrust) and u2 (moment about C in B) of the rotor thrusts.
struct ThrustAndMoment {
  double u1 = 0.0;
  Eigen::Vector3d u2 = Eigen::Vector3d::Zero();
};
ThrustAndMoment mix(const QuadrotorBody& body, const RotorThrusts& f);
/// The rotor thrusts of (u1, u2): the inverse of mix (not clamped).
RotorThrusts unmix(const QuadrotorBody& body, const ThrustAndMoment& u);

/// Newton-Euler: the accelerations of the state under the rotor thrusts f.
QuadrotorAccelerations quadrotorAccelerations(const QuadrotorBody& body, const QuadrotorState& s,
                                              const RotorThrusts& f);

/// The position and attitude controller of the file comment.
struct QuadrotorController {
  std::array<Expression, 3> position;  ///< r_d(t), in I
  Expression yaw;                      ///< psi_d(t)
  double position_frequency = 2.0;     ///< wn of the position loop (rad/s)
  double attitude_frequency = 12.0;    ///< wn of the attitude loop (rad/s)
  double damping = 1.0;                ///< zeta of both loops
  std::optional<double> flip_start;    ///< a full turn about x_d from this time ...
  double flip_duration = 0.6;          ///< ... taking this long (s)
  double flip_thrust = 0.6;            ///< least collective thrust during the flip, times m |g|

  /// The clamped rotor thrusts at time t and state s.
  RotorThrusts thrusts(const QuadrotorBody& body, double t, const QuadrotorState& s) const;
};

/// One RK4 step of h of the controlled quadrotor from time t (the controller evaluated at every
/// stage), the quaternion normalized after the step.
void stepQuadrotor(const QuadrotorBody& body, const QuadrotorController& control, double t,
                   double h, QuadrotorState& s);

/// A quadrotor of a scene: the frame whose free joint it flies (its six coordinates follow the
/// simulated state, the attitude as the joint's Euler angles), its body, start and controller.
struct QuadrotorSpec {
  std::string frame_name;
  int frame = -1;
  std::array<int, 6> coordinates{};  ///< x, y, z, then the three angles in sequence order
  std::string sequence = "zyx";      ///< the joint's Euler sequence (EulerSequence::name())
  QuadrotorBody body;
  QuadrotorState initial;
  QuadrotorController control;
  int line = 1, column = 1;  ///< where it is written, for errors while evaluating
};

/// The flight's last grid state (Data's cache) and the thrusts at the last evaluated time.
struct QuadrotorCache {
  long step = -1;
  QuadrotorState state;
  RotorThrusts thrust = RotorThrusts::Zero();
};

}  // namespace kinviz
