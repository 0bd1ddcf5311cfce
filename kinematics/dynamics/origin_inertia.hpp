#pragma once
// A rigid body's inertia about the origin of the frame N it is expressed in, the form the
// recursive dynamics algorithms work in (Featherstone's): the mass m, its first moment
// h = m N_r_NC and the rotational inertia I_N about N's origin. Bodies welded together add part
// by part, and a change of frame is two rotations and a rank-two update: no division by a mass.
//   I v:  angular = I_N omega + h x v_N,   linear = m v_N - h x omega.

#include <Eigen/Core>

#include "kinematics/multibody/node_transform.hpp"
#include "kinematics/spatial/spatial_inertia.hpp"
#include "kinematics/spatial/spatial_vector.hpp"

namespace kinviz {

/// Rigid-body inertia about N's origin in N's coordinates: m >= 0, h = m c, I_N symmetric.
struct OriginInertia {
  double m = 0.0;                               ///< mass
  Eigen::Vector3d h = Eigen::Vector3d::Zero();  ///< first moment of mass m N_r_NC
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();  ///< rotational inertia about N's origin

  /// The same body as a SpatialInertia holds it (about its centre of mass).
  static OriginInertia of(const SpatialInertia& s) {
    return {s.mass(), s.mass() * s.centreOfMass(), s.rotationalInertiaAtOrigin()};
  }
  /// I v, the momentum of the body moving with v.
  Force operator*(const Motion& v) const {
    return {I * v.angular() + h.cross(v.linear()), m * v.linear() - h.cross(v.angular())};
  }
  /// Adds this body, placed by X (N in P), to `parent` (in P's coordinates about P's origin):
  ///   h' = R h, I' = R I R^T;  h_P = h' + m r,
  ///   I_P = I' - [r][h'] - [h'][r] - m [r][r] = I' - (h' r^T + r h'^T) + 2 (r.h') E
  ///         - m r r^T + m |r|^2 E   (r = P_r_PN, [a][b] = b a^T - (a.b) E).
  void addToParent(const NodeTransform& X, OriginInertia& parent) const {
    const Eigen::Matrix3d& R = X.R_PN;
    const Eigen::Vector3d& r = X.P_r_PN;
    const Eigen::Vector3d hr = R * h;
    const Eigen::Matrix3d RI = R * I;
    const Eigen::Vector3d mr = m * r;
    parent.I.noalias() += RI * R.transpose();
    parent.I.noalias() -= hr * r.transpose() + r * hr.transpose() + mr * r.transpose();
    parent.I.diagonal().array() += 2.0 * r.dot(hr) + mr.dot(r);
    parent.h += hr + mr;
    parent.m += m;
  }
};

}  // namespace kinviz
