#include "kinematics/spatial/transform.hpp"

#include <sstream>
#include <stdexcept>

#include "kinematics/spatial/rotation.hpp"
#include "kinematics/spatial/so3.hpp"

namespace kinviz {

Transform::Transform() : R_IB_(Eigen::Matrix3d::Identity()), I_r_OB_(Eigen::Vector3d::Zero()) {}

Transform::Transform(const Eigen::Matrix3d& R_IB, const Eigen::Vector3d& I_r_OB)
    : R_IB_(R_IB), I_r_OB_(I_r_OB) {
  requireRotationMatrix(R_IB, "Transform: rotation part");
  if (!I_r_OB.allFinite()) {
    throw std::invalid_argument("Transform: translation part must be finite");
  }
}

Transform::Transform(const Eigen::Matrix4d& T_IB)
    : Transform(Eigen::Matrix3d(T_IB.topLeftCorner<3, 3>()),
                Eigen::Vector3d(T_IB.topRightCorner<3, 1>())) {
  const Eigen::RowVector4d bottom = T_IB.row(3);
  if (bottom != Eigen::RowVector4d(0.0, 0.0, 0.0, 1.0)) {
    std::ostringstream os;
    os << "Transform: expected the bottom row of a homogeneous transform to be [0 0 0 1], got ["
       << bottom << "]";
    throw std::invalid_argument(os.str());
  }
}

Transform::Transform(Unchecked, const Eigen::Matrix3d& R_IB, const Eigen::Vector3d& I_r_OB)
    : R_IB_(R_IB), I_r_OB_(I_r_OB) {}

Transform Transform::fromRotation(const Eigen::Matrix3d& R_IB) {
  return Transform(R_IB, Eigen::Vector3d::Zero());
}

Transform Transform::fromTranslation(const Eigen::Vector3d& I_r_OB) {
  return Transform(Eigen::Matrix3d::Identity(), I_r_OB);
}

Eigen::Matrix4d Transform::matrix() const {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R_IB_;
  T.topRightCorner<3, 1>() = I_r_OB_;
  return T;
}

Transform Transform::inverse() const {
  const Eigen::Matrix3d R_BI = R_IB_.transpose();
  return Transform(Unchecked{}, R_BI, -(R_BI * I_r_OB_));
}

Transform Transform::operator*(const Transform& T_BC) const {
  // R_IC = R_IB R_BC, I_r_OC = I_r_OB + R_IB B_r_BC.
  return Transform(Unchecked{}, R_IB_ * T_BC.R_IB_, I_r_OB_ + R_IB_ * T_BC.I_r_OB_);
}

Eigen::Vector3d Transform::transformPoint(const Eigen::Vector3d& B_r_BP) const {
  return I_r_OB_ + R_IB_ * B_r_BP;
}

Eigen::Vector3d Transform::transformDirection(const Eigen::Vector3d& B_v) const {
  return R_IB_ * B_v;
}

bool Transform::isApprox(const Transform& other, double tol) const {
  return (R_IB_ - other.R_IB_).cwiseAbs().maxCoeff() <= tol &&
         (I_r_OB_ - other.I_r_OB_).cwiseAbs().maxCoeff() <= tol;
}

Transform expSE3(const Se3Tangent& xi) {
  if (!xi.angular.allFinite() || !xi.linear.allFinite()) {
    throw std::invalid_argument("expSE3: expected finite angular and linear parts");
  }
  // expSO3 is orthonormal to rounding, so the checked constructor always accepts it.
  return Transform(expSO3(xi.angular), leftJacobianSO3(xi.angular) * xi.linear);
}

Se3Tangent logSE3(const Transform& T) {
  Se3Tangent xi;
  xi.angular = logSO3(T.rotation());
  xi.linear = leftJacobianInverseSO3(xi.angular) * T.translation();
  return xi;
}

Eigen::Matrix4d hatSE3(const Se3Tangent& xi) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Zero();
  X.topLeftCorner<3, 3>() = hat(xi.angular);
  X.topRightCorner<3, 1>() = xi.linear;
  return X;
}

}  // namespace kinviz
