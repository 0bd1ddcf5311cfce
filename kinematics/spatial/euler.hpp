#pragma once
// Euler and Tait-Bryan angles for all 12 axis sequences, intrinsic or extrinsic (24 conventions),
// their rates and their second derivatives.
//
// Intrinsic a-b-c with angles (q1, q2, q3): turn about a, then about the new (once turned) b,
// then about the twice-turned c: R_IB = R_a(q1) * R_b(q2) * R_c(q3).
// Extrinsic a-b-c with angles (q1, q2, q3): turn about I's fixed a, then fixed b, then fixed c:
// R_IB = R_c(q3) * R_b(q2) * R_a(q1). Angles are always listed in the order they are applied, so
// extrinsic a-b-c (q1, q2, q3) equals intrinsic c-b-a (q3, q2, q1).

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "kinematics/spatial/rotation.hpp"

namespace kinviz {

/// |cos q2| (Tait-Bryan) or |sin q2| (proper Euler) below which a configuration is singular
/// (gimbal lock: the first and third axes are parallel; |det E| equals this quantity). Choosing
/// the gimbal-lock solution there changes the reconstructed matrix by at most about this much.
inline constexpr double kEulerSingularityTolerance = 1e-12;

/// An Euler axis sequence: three axes, consecutive axes different, intrinsic or extrinsic.
struct EulerSequence {
  std::array<Axis, 3> axes{Axis::Z, Axis::X, Axis::Z};  ///< axes in the order of application
  bool intrinsic = true;  ///< true: about the turned axes; false: about I's fixed axes

  /// Parses "zxz", "ZYX", "z-y-x", "intrinsic zyx", "extrinsic xyz" (intrinsic if no prefix);
  /// nullopt if the text is not such a sequence.
  static std::optional<EulerSequence> parse(std::string_view text);
  /// As parse(), but throws std::invalid_argument naming the text and the accepted forms.
  static EulerSequence fromName(std::string_view text);
  /// "intrinsic zxz" or "extrinsic xyz"; parse(name()) gives the sequence back.
  std::string name() const;
  /// True if all three axes differ (Tait-Bryan/Cardan), false for proper Euler (first == third).
  bool isTaitBryan() const;
  /// True if consecutive axes differ.
  bool isValid() const;
  /// All 24 conventions: the 12 axis sequences intrinsic, then the same 12 extrinsic.
  static std::span<const EulerSequence> all();

  bool operator==(const EulerSequence&) const = default;
};

/// Intrinsic z-x-z, the seeds' Euler angles.
inline constexpr EulerSequence kEulerZxz{{Axis::Z, Axis::X, Axis::Z}, true};
/// Intrinsic z-y-x, the seeds' Tait-Bryan (yaw, pitch, roll) angles.
inline constexpr EulerSequence kTaitBryanZyx{{Axis::Z, Axis::Y, Axis::X}, true};

/// Which frame an angular velocity is expressed in: I_omega_IB or B_omega_IB.
enum class ExpressedIn { Inertial, Body };

// ---------------------------------------------------------------------------------------------
// Angles <-> rotation matrix
// ---------------------------------------------------------------------------------------------

/// R_IB of the angles (q1, q2, q3) in `sequence` (see the file comment); throws
/// std::invalid_argument for an invalid sequence.
Eigen::Matrix3d eulerToRotation(const EulerSequence& sequence, const Eigen::Vector3d& angles);

/// Angles of a rotation matrix, with a flag for gimbal lock.
struct EulerAngles {
  Eigen::Vector3d angles;  ///< (q1, q2, q3) in the order of application
  bool singular = false;   ///< gimbal lock: only q1 +/- q3 is determined; q3 ~ 0 was chosen
};

/// Angles (q1, q2, q3) with eulerToRotation(sequence, angles) = R_IB; q1, q3 in [-pi, pi],
/// q2 in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler). At gimbal lock returns the
/// solution with q3 ~ 0 and singular = true. Never NaN for a finite R_IB. Throws
/// std::invalid_argument for an invalid sequence or a matrix that is not a rotation (tol 1e-6).
EulerAngles rotationToEuler(const EulerSequence& sequence, const Eigen::Matrix3d& R_IB);

// ---------------------------------------------------------------------------------------------
// Angle rates <-> angular velocity, angle accelerations <-> angular acceleration
// ---------------------------------------------------------------------------------------------

/// E(angles) with omega = E * d(angles)/dt, for I_omega_IB (Inertial) or B_omega_IB (Body);
/// closed form: the columns are the rotation axes of q1, q2, q3 in the chosen frame.
Eigen::Matrix3d eulerRateMatrix(const EulerSequence& sequence, const Eigen::Vector3d& angles,
                                ExpressedIn frame);
/// dE/dt for angles moving at `rates` (closed form).
Eigen::Matrix3d eulerRateMatrixDerivative(const EulerSequence& sequence,
                                          const Eigen::Vector3d& angles,
                                          const Eigen::Vector3d& rates, ExpressedIn frame);
/// omega = E(angles) * rates, I_omega_IB or B_omega_IB.
Eigen::Vector3d eulerRatesToAngularVelocity(const EulerSequence& sequence,
                                            const Eigen::Vector3d& angles,
                                            const Eigen::Vector3d& rates, ExpressedIn frame);
/// alpha = E * accelerations + dE/dt * rates, the exact angular acceleration d(omega)/dt in the
/// chosen frame (for Body: the derivative of the body components, equal to R_IB^T I_alpha).
Eigen::Vector3d eulerAccelerationsToAngularAcceleration(const EulerSequence& sequence,
                                                        const Eigen::Vector3d& angles,
                                                        const Eigen::Vector3d& rates,
                                                        const Eigen::Vector3d& accelerations,
                                                        ExpressedIn frame);

/// Angle rates or accelerations solved from an angular velocity or acceleration.
struct EulerRates {
  Eigen::Vector3d rates;  ///< d(angles)/dt, or d^2(angles)/dt^2
  bool singular = false;  ///< E not invertible: minimum-norm least-squares solution returned
};

/// rates with E(angles) * rates = omega; at gimbal lock the minimum-norm least-squares rates
/// and singular = true (never NaN for finite input).
EulerRates angularVelocityToEulerRates(const EulerSequence& sequence, const Eigen::Vector3d& angles,
                                       const Eigen::Vector3d& omega, ExpressedIn frame);
/// accelerations with E * accelerations + dE/dt * rates = alpha; singular as above.
EulerRates angularAccelerationToEulerAccelerations(const EulerSequence& sequence,
                                                   const Eigen::Vector3d& angles,
                                                   const Eigen::Vector3d& rates,
                                                   const Eigen::Vector3d& alpha, ExpressedIn frame);

}  // namespace kinviz
