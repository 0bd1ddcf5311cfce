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

/// Spatial motion vector (velocity or acceleration): angular part and linear part at the origin.
class Motion {
 public:
  Motion() : angular_(Eigen::Vector3d::Zero()), linear_(Eigen::Vector3d::Zero()) {}
  Motion(const Eigen::Vector3d& angular, const Eigen::Vector3d& linear)
      : angular_(angular), linear_(linear) {}
  static Motion zero() { return {}; }

  /// omega (or alpha for an acceleration).
  const Eigen::Vector3d& angular() const { return angular_; }
  Eigen::Vector3d& angular() { return angular_; }
  /// velocity of the body point at the origin (or its rate).
  const Eigen::Vector3d& linear() const { return linear_; }
  Eigen::Vector3d& linear() { return linear_; }

  Motion& operator+=(const Motion& o) {
    angular_ += o.angular_;
    linear_ += o.linear_;
    return *this;
  }
  Motion& operator-=(const Motion& o) {
    angular_ -= o.angular_;
    linear_ -= o.linear_;
    return *this;
  }

 private:
  Eigen::Vector3d angular_;
  Eigen::Vector3d linear_;
};

/// Spatial force vector: moment about the origin (angular) and resultant force (linear).
class Force {
 public:
  Force() : angular_(Eigen::Vector3d::Zero()), linear_(Eigen::Vector3d::Zero()) {}
  Force(const Eigen::Vector3d& angular, const Eigen::Vector3d& linear)
      : angular_(angular), linear_(linear) {}
  static Force zero() { return {}; }

  /// n, the moment about the origin.
  const Eigen::Vector3d& angular() const { return angular_; }
  Eigen::Vector3d& angular() { return angular_; }
  /// f, the resultant force.
  const Eigen::Vector3d& linear() const { return linear_; }
  Eigen::Vector3d& linear() { return linear_; }

  Force& operator+=(const Force& o) {
    angular_ += o.angular_;
    linear_ += o.linear_;
    return *this;
  }
  Force& operator-=(const Force& o) {
    angular_ -= o.angular_;
    linear_ -= o.linear_;
    return *this;
  }

 private:
  Eigen::Vector3d angular_;
  Eigen::Vector3d linear_;
};

inline Motion operator+(const Motion& a, const Motion& b) {
  return {a.angular() + b.angular(), a.linear() + b.linear()};
}
inline Motion operator-(const Motion& a, const Motion& b) {
  return {a.angular() - b.angular(), a.linear() - b.linear()};
}
inline Motion operator*(double s, const Motion& m) {
  return {s * m.angular(), s * m.linear()};
}
inline Force operator+(const Force& a, const Force& b) {
  return {a.angular() + b.angular(), a.linear() + b.linear()};
}
inline Force operator-(const Force& a, const Force& b) {
  return {a.angular() - b.angular(), a.linear() - b.linear()};
}
inline Force operator*(double s, const Force& f) {
  return {s * f.angular(), s * f.linear()};
}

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
