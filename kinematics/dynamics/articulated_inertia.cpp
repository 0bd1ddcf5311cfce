#include "kinematics/dynamics/articulated_inertia.hpp"

namespace kinviz {

namespace {

Eigen::Matrix3d hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace

ArticulatedInertia ArticulatedInertia::fromRigid(const SpatialInertia& I) {
  ArticulatedInertia A;
  A.angular = I.rotationalInertiaAtOrigin();
  A.coupling = I.mass() * hat(I.centreOfMass());
  A.linear = I.mass() * Eigen::Matrix3d::Identity();
  return A;
}

void ArticulatedInertia::subtractOuter(const Force& U, double inv_D) {
  const Eigen::Vector3d Ua = U.angular() * inv_D;
  angular.noalias() -= Ua * U.angular().transpose();
  coupling.noalias() -= Ua * U.linear().transpose();
  linear.noalias() -= (U.linear() * inv_D) * U.linear().transpose();
}

// Rotated blocks I', H', M' = R (.) R^T, then the origin moved by r (N's origin in P):
//   I_P = I' - H' r^ + r^ H'^T - r^ M' r^,  H_P = H' + r^ M',  M_P = M'.
void ArticulatedInertia::addToParent(const NodeTransform& X, ArticulatedInertia& parent) const {
  const Eigen::Matrix3d& R = X.R_PN;
  const Eigen::Matrix3d Ir = R * angular * R.transpose();
  const Eigen::Matrix3d Hr = R * coupling * R.transpose();
  const Eigen::Matrix3d Mr = R * linear * R.transpose();
  const Eigen::Matrix3d rh = hat(X.P_r_PN);
  const Eigen::Matrix3d rM = rh * Mr;
  const Eigen::Matrix3d Hp = Hr + rM;
  // I' - H' r^ + r^ H'^T - r^ M' r^ = I' + (r^ H'^T - H' r^) - rM r^; with H_P = H' + rM:
  // - H_P r^ = -H' r^ - rM r^, and r^ H'^T = -(H' r^)^T, so I_P = I' - H_P r^ - (H' r^)^T.
  const Eigen::Matrix3d Hr_rh = Hr * rh;
  parent.angular += Ir - Hp * rh - Hr_rh.transpose();
  parent.coupling += Hp;
  parent.linear += Mr;
}

}  // namespace kinviz
