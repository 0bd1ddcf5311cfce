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
// The inputs (u1, u2) or the four thrusts are written in the scene as expressions of the state
// (quadrotor_law.hpp); the thrusts they ask for are capped to what the rotors can give:
// f_i in [0, f_max] (rotors only push; f_max only when the scene gives one).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <optional>

namespace kinviz {

/// The body and its rotors.
struct QuadrotorBody {
  double mass = 0.5;                                                               ///< m (kg)
  Eigen::Matrix3d inertia = Eigen::Vector3d(2.3e-3, 2.3e-3, 4.0e-3).asDiagonal();  ///< I_C, in B
  double arm = 0.3;                          ///< L: from C to each rotor (m)
  double drag = 0.02;                        ///< gamma: drag torque per unit thrust, k_M / k_F (m)
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< I_g
  std::optional<double> max_thrust;          ///< f_max of each rotor (N), if it has one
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

/// The thrusts the rotors can give: each f_i clamped to [0, f_max] (to >= 0 without f_max).
RotorThrusts capThrusts(const QuadrotorBody& body, const RotorThrusts& f);

/// Newton-Euler: the accelerations of the state under the rotor thrusts f.
QuadrotorAccelerations quadrotorAccelerations(const QuadrotorBody& body, const QuadrotorState& s,
                                              const RotorThrusts& f);

/// The rotor thrusts the quadrotor is flown with, at time t and state s.
using QuadrotorInput = std::function<RotorThrusts(double t, const QuadrotorState& s)>;

/// One RK4 step of h from time t under the thrusts `input` (evaluated at every stage), the
/// quaternion normalized after the step.
void stepQuadrotor(const QuadrotorBody& body, const QuadrotorInput& input, double t, double h,
                   QuadrotorState& s);

}  // namespace kinviz
