#pragma once
// Velocities and accelerations of points of a rigid body, and differentiation in a moving frame.
// All vectors of one call are expressed in the same frame, unless a name says otherwise.

#include <Eigen/Core>

namespace kinviz {

/// v_Q = v_P + omega x r_PQ: velocity of body point Q from that of body point P and the body's
/// angular velocity omega.
Eigen::Vector3d pointVelocity(const Eigen::Vector3d& v_P, const Eigen::Vector3d& omega,
                              const Eigen::Vector3d& r_PQ);

/// a_Q = a_P + alpha x r_PQ + omega x (omega x r_PQ), with alpha = d(omega)/dt.
Eigen::Vector3d pointAcceleration(const Eigen::Vector3d& a_P, const Eigen::Vector3d& omega,
                                  const Eigen::Vector3d& alpha, const Eigen::Vector3d& r_PQ);

/// B(dr/dt) = d(B_r)/dt + B_omega_IB x B_r: the inertial time derivative of a vector r, in B's
/// coordinates, from its B coordinates B_r, their rate d(B_r)/dt and B's angular velocity.
Eigen::Vector3d movingFrameDerivative(const Eigen::Vector3d& B_r, const Eigen::Vector3d& Bdot_r,
                                      const Eigen::Vector3d& B_omega_IB);

/// Velocity of a point P that moves relative to body B: v_P = v_B + omega x r_BP + v_rel, with
/// v_rel the velocity of P as seen in B (the rate of r_BP's B coordinates, rotated to this frame).
Eigen::Vector3d movingPointVelocity(const Eigen::Vector3d& v_B, const Eigen::Vector3d& omega,
                                    const Eigen::Vector3d& r_BP, const Eigen::Vector3d& v_rel);

/// Acceleration of a point moving relative to body B:
/// a_P = a_B + alpha x r_BP + omega x (omega x r_BP) + 2 omega x v_rel + a_rel (Coriolis term
/// 2 omega x v_rel; a_rel the acceleration of P as seen in B).
Eigen::Vector3d movingPointAcceleration(const Eigen::Vector3d& a_B, const Eigen::Vector3d& omega,
                                        const Eigen::Vector3d& alpha, const Eigen::Vector3d& r_BP,
                                        const Eigen::Vector3d& v_rel, const Eigen::Vector3d& a_rel);

}  // namespace kinviz
