#pragma once
// Twists (spatial velocities) and spatial accelerations of a rigid body, with the reference point
// and the expressed-in frame carried along, and named parts instead of a [v; w] or [w; v] vector.
//
// A Twist of body B relative to frame I holds angular = omega_IB and linear = v_P, the velocity
// of the body point P that is (at this instant) at the reference point. All three vectors, the
// reference point's position r_OP included, are coordinates in the `frame` basis; O is a fixed
// origin shared by every re-expression (expressedIn only changes the basis).
// Moving the reference point uses the seeds' v_Q = v_P + omega x r_PQ.

#include <Eigen/Core>
#include <string>

namespace kinviz {

class Transform;

/// Spatial velocity of a rigid body: omega and the velocity of the body point at a reference point.
class Twist {
 public:
  /// A twist with angular part omega, linear part v_P at reference point r_OP, all in the
  /// coordinates of `frame`; `pointName` may be empty. Throws std::invalid_argument if a vector
  /// is not finite.
  Twist(const Eigen::Vector3d& angular, const Eigen::Vector3d& linear,
        const Eigen::Vector3d& referencePoint, std::string frame, std::string pointName = "");

  /// omega, the angular velocity.
  const Eigen::Vector3d& angular() const { return angular_; }
  /// v_P, the velocity of the body point at the reference point P.
  const Eigen::Vector3d& linear() const { return linear_; }
  /// r_OP, the reference point's position.
  const Eigen::Vector3d& referencePoint() const { return referencePoint_; }
  /// Name of the reference point ("" if unnamed).
  const std::string& pointName() const { return pointName_; }
  /// Name of the frame whose coordinates all parts are given in.
  const std::string& frame() const { return frame_; }

  /// v_Q = v_P + omega x (r_OQ - r_OP): the velocity of the body point at r_OQ.
  Eigen::Vector3d velocityAt(const Eigen::Vector3d& r_OQ) const;
  /// The same motion with reference point Q at r_OQ: linear' = linear + angular x (r_OQ - r_OP).
  Twist shiftedTo(const Eigen::Vector3d& r_OQ, std::string pointName = "") const;
  /// The same motion in the coordinates of frame `frame`: every part (reference point included)
  /// multiplied by R_new_old. Throws std::invalid_argument unless R_new_old is a rotation.
  Twist expressedIn(const Eigen::Matrix3d& R_new_old, std::string frame) const;
  /// The same motion in a frame whose origin differs too (frames at rest relative to each
  /// other): angular and linear rotated, reference point mapped by T_new_old.
  Twist transformedBy(const Transform& T_new_old, std::string frame) const;

 private:
  Eigen::Vector3d angular_;
  Eigen::Vector3d linear_;
  Eigen::Vector3d referencePoint_;
  std::string frame_;
  std::string pointName_;
};

/// Twist of C relative to I from those of B relative to I and C relative to B (both in the same
/// frame): omega_IC = omega_IB + omega_BC, and the linear parts add at a common point (the
/// second is shifted to the first's reference point). Throws std::invalid_argument if the frames
/// differ.
Twist composeTwists(const Twist& twist_IB, const Twist& twist_BC);

/// Acceleration of a rigid body: alpha = d(omega)/dt and the (classical) acceleration a_P of the
/// body point at the reference point P, in the coordinates of `frame`. Not Featherstone's
/// spatial acceleration: a_P includes the centripetal term.
class SpatialAcceleration {
 public:
  /// alpha, a_P at r_OP, all in the coordinates of `frame`; throws std::invalid_argument if a
  /// vector is not finite.
  SpatialAcceleration(const Eigen::Vector3d& angular, const Eigen::Vector3d& linear,
                      const Eigen::Vector3d& referencePoint, std::string frame,
                      std::string pointName = "");

  /// alpha, the angular acceleration.
  const Eigen::Vector3d& angular() const { return angular_; }
  /// a_P, the acceleration of the body point at the reference point P.
  const Eigen::Vector3d& linear() const { return linear_; }
  /// r_OP, the reference point's position.
  const Eigen::Vector3d& referencePoint() const { return referencePoint_; }
  /// Name of the reference point ("" if unnamed).
  const std::string& pointName() const { return pointName_; }
  /// Name of the frame whose coordinates all parts are given in.
  const std::string& frame() const { return frame_; }

  /// a_Q = a_P + alpha x r_PQ + omega x (omega x r_PQ) for the body point at r_OQ; omega is the
  /// body's angular velocity in the same coordinates.
  Eigen::Vector3d accelerationAt(const Eigen::Vector3d& r_OQ, const Eigen::Vector3d& omega) const;
  /// The same motion with reference point Q at r_OQ (needs omega, as accelerationAt).
  SpatialAcceleration shiftedTo(const Eigen::Vector3d& r_OQ, const Eigen::Vector3d& omega,
                                std::string pointName = "") const;
  /// Every part multiplied by R_new_old, in the coordinates of `frame`.
  SpatialAcceleration expressedIn(const Eigen::Matrix3d& R_new_old, std::string frame) const;

 private:
  Eigen::Vector3d angular_;
  Eigen::Vector3d linear_;
  Eigen::Vector3d referencePoint_;
  std::string frame_;
  std::string pointName_;
};

}  // namespace kinviz
