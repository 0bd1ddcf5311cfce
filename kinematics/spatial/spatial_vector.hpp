#pragma once
// Spatial motion and force vectors of the dynamics algorithms (Featherstone's notation), with
// named parts instead of a 6-vector: which half comes first never matters.
//
// A Motion of body B in the coordinates of frame N holds angular = N_omega_IB and linear = the
// velocity of the body point at N's origin (a twist at N's origin). Spatial accelerations are
// Motions too: angular = alpha, linear = d/dt of that velocity field at the fixed point (not the
// classical acceleration a_P; the two differ by omega x v_P).
// A Force in the coordinates of N holds angular = the moment about N's origin and linear = the
// resultant force. The power of a force on a motion is dot(m, f).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kinviz {

/// A spatial vector of one kind (motion or force): an angular part and a linear part, both in
/// the coordinates of one frame N. The kind is a tag, so a motion is never added to a force and
/// dot() pairs a motion with a force only; the parts are named, never indexed.
template <class Kind>
class SpatialVector {
 public:
  SpatialVector() : angular_(Eigen::Vector3d::Zero()), linear_(Eigen::Vector3d::Zero()) {}
  SpatialVector(const Eigen::Vector3d& angular, const Eigen::Vector3d& linear)
      : angular_(angular), linear_(linear) {}
  static SpatialVector zero() { return {}; }

  /// Motion: omega (alpha for an acceleration). Force: n, the moment about N's origin.
  const Eigen::Vector3d& angular() const { return angular_; }
  Eigen::Vector3d& angular() { return angular_; }
  /// Motion: the velocity of the body point at N's origin (or its rate). Force: the resultant f.
  const Eigen::Vector3d& linear() const { return linear_; }
  Eigen::Vector3d& linear() { return linear_; }

  SpatialVector& operator+=(const SpatialVector& o) {
    angular_ += o.angular_;
    linear_ += o.linear_;
    return *this;
  }
  SpatialVector& operator-=(const SpatialVector& o) {
    angular_ -= o.angular_;
    linear_ -= o.linear_;
    return *this;
  }
  friend SpatialVector operator+(const SpatialVector& a, const SpatialVector& b) {
    return {a.angular_ + b.angular_, a.linear_ + b.linear_};
  }
  friend SpatialVector operator-(const SpatialVector& a, const SpatialVector& b) {
    return {a.angular_ - b.angular_, a.linear_ - b.linear_};
  }
  friend SpatialVector operator*(double s, const SpatialVector& v) {
    return {s * v.angular_, s * v.linear_};
  }

 private:
  Eigen::Vector3d angular_;
  Eigen::Vector3d linear_;
};

struct MotionVectorTag {};
struct ForceVectorTag {};

/// Spatial motion vector (velocity or acceleration): angular part and linear part at the origin.
using Motion = SpatialVector<MotionVectorTag>;
/// Spatial force vector: moment about the origin (angular) and resultant force (linear).
using Force = SpatialVector<ForceVectorTag>;

/// Power of force f on motion m: omega . n + v . f.
inline double dot(const Motion& m, const Force& f) {
  return m.angular().dot(f.angular()) + m.linear().dot(f.linear());
}

/// v x m = (omega x m_w, omega x m_v + v x m_w): the rate of a motion vector m carried by a
/// body moving with v.
inline Motion cross(const Motion& v, const Motion& m) {
  return {v.angular().cross(m.angular()),
          v.angular().cross(m.linear()) + v.linear().cross(m.angular())};
}

/// v x* f = (omega x n + v x f, omega x f): the rate of a force vector f carried by a body
/// moving with v.
inline Force cross(const Motion& v, const Force& f) {
  return {v.angular().cross(f.angular()) + v.linear().cross(f.linear()),
          v.angular().cross(f.linear())};
}

}  // namespace kinviz
