#pragma once
// Rotation matrices, the hat/vee map and the angular-velocity relations of the seeds.
//
// Convention: R_IB maps coordinates in B to coordinates in I, I_r = R_IB * B_r, and
// R_BI = R_IB^T. Rotations compose as R_CI = R_CB * R_BI. The angular velocity of B relative to
// I satisfies hat(I_omega_IB) = dR_IB/dt * R_IB^T and hat(B_omega_IB) = R_IB^T * dR_IB/dt.

#include <Eigen/Core>
#include <string_view>

namespace kinviz {

/// A coordinate axis of a frame.
enum class Axis { X, Y, Z };

/// The index 0, 1, 2 of X, Y, Z.
int axisIndex(Axis axis);
/// The lower-case letter 'x', 'y' or 'z' of the axis.
char axisLetter(Axis axis);
/// The unit vector along the axis.
Eigen::Vector3d axisVector(Axis axis);

// ---------------------------------------------------------------------------------------------
// Skew-symmetric matrices
// ---------------------------------------------------------------------------------------------

/// hat(w): the skew-symmetric matrix with hat(w) * r = w x r.
Eigen::Matrix3d hat(const Eigen::Vector3d& w);
/// vee(W): the vector w with hat(w) = (W - W^T) / 2, the skew part of W.
Eigen::Vector3d vee(const Eigen::Matrix3d& W);

// ---------------------------------------------------------------------------------------------
// Elementary rotations (active): R_IB of a frame B turned by `angle` (rad) about an axis of I
// ---------------------------------------------------------------------------------------------

/// R_IB for B turned by `angle` about I's x axis: [1 0 0; 0 c -s; 0 s c].
Eigen::Matrix3d rotX(double angle);
/// R_IB for B turned by `angle` about I's y axis: [c 0 s; 0 1 0; -s 0 c].
Eigen::Matrix3d rotY(double angle);
/// R_IB for B turned by `angle` about I's z axis: [c -s 0; s c 0; 0 0 1].
Eigen::Matrix3d rotZ(double angle);
/// rotX, rotY or rotZ according to `axis`.
Eigen::Matrix3d rotAbout(Axis axis, double angle);

// ---------------------------------------------------------------------------------------------
// Checks, composition, inversion
// ---------------------------------------------------------------------------------------------

/// True if R is finite, orthonormal (|R^T R - I| <= tol element-wise) and det(R) > 0.
bool isRotationMatrix(const Eigen::Matrix3d& R, double tol = 1e-9);
/// Throws std::invalid_argument "<where>: expected a rotation matrix ..." unless
/// isRotationMatrix(R, tol).
void requireRotationMatrix(const Eigen::Matrix3d& R, std::string_view where, double tol = 1e-6);
/// The rotation matrix nearest to M in the Frobenius norm (U V^T of the SVD, det fixed to +1);
/// throws std::invalid_argument if M is not finite.
Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& M);
/// R_BI = R_IB^T, the inverse of a rotation matrix.
Eigen::Matrix3d inverseRotation(const Eigen::Matrix3d& R_IB);
/// R_CI = R_CB * R_BI: first I -> B, then B -> C.
Eigen::Matrix3d composeRotations(const Eigen::Matrix3d& R_CB, const Eigen::Matrix3d& R_BI);

// ---------------------------------------------------------------------------------------------
// Angular velocity
// ---------------------------------------------------------------------------------------------

/// I_omega_IB = vee(dR_IB/dt * R_IB^T), the angular velocity of B relative to I expressed in I.
Eigen::Vector3d inertialAngularVelocity(const Eigen::Matrix3d& R_IB,
                                        const Eigen::Matrix3d& Rdot_IB);
/// B_omega_IB = vee(R_IB^T * dR_IB/dt), the angular velocity of B relative to I expressed in B.
Eigen::Vector3d bodyAngularVelocity(const Eigen::Matrix3d& R_IB, const Eigen::Matrix3d& Rdot_IB);
/// dR_IB/dt = hat(I_omega_IB) * R_IB.
Eigen::Matrix3d rotationRateFromInertial(const Eigen::Matrix3d& R_IB,
                                         const Eigen::Vector3d& I_omega_IB);
/// dR_IB/dt = R_IB * hat(B_omega_IB).
Eigen::Matrix3d rotationRateFromBody(const Eigen::Matrix3d& R_IB,
                                     const Eigen::Vector3d& B_omega_IB);
/// I_omega_IC = I_omega_IB + I_omega_BC: angular velocities of consecutive rotations add when
/// expressed in the same frame.
Eigen::Vector3d composeAngularVelocities(const Eigen::Vector3d& I_omega_IB,
                                         const Eigen::Vector3d& I_omega_BC);
/// I_omega_IC = I_omega_IB + R_IB * B_omega_BC, for B_omega_BC given in B's coordinates.
Eigen::Vector3d composeAngularVelocities(const Eigen::Vector3d& I_omega_IB,
                                         const Eigen::Matrix3d& R_IB,
                                         const Eigen::Vector3d& B_omega_BC);

}  // namespace kinviz
