#include "kinematics/spatial/rotation.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace kinviz {

int axisIndex(Axis axis) {
  return static_cast<int>(axis);
}

char axisLetter(Axis axis) {
  return static_cast<char>('x' + axisIndex(axis));
}

Eigen::Vector3d axisVector(Axis axis) {
  return Eigen::Vector3d::Unit(axisIndex(axis));
}

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d W;
  W << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return W;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& W) {
  return 0.5 * Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

Eigen::Matrix3d rotX(double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Eigen::Matrix3d R;
  R << 1.0, 0.0, 0.0,  //
      0.0, c, -s,      //
      0.0, s, c;
  return R;
}

Eigen::Matrix3d rotY(double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Eigen::Matrix3d R;
  R << c, 0.0, s,     //
      0.0, 1.0, 0.0,  //
      -s, 0.0, c;
  return R;
}

Eigen::Matrix3d rotZ(double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Eigen::Matrix3d R;
  R << c, -s, 0.0,  //
      s, c, 0.0,    //
      0.0, 0.0, 1.0;
  return R;
}

Eigen::Matrix3d rotAbout(Axis axis, double angle) {
  switch (axis) {
    case Axis::X:
      return rotX(angle);
    case Axis::Y:
      return rotY(angle);
    case Axis::Z:
      return rotZ(angle);
  }
  throw std::invalid_argument("rotAbout: axis must be Axis::X, Axis::Y or Axis::Z");
}

bool isRotationMatrix(const Eigen::Matrix3d& R, double tol) {
  if (!R.allFinite()) return false;
  const double orthoError = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return orthoError <= tol && R.determinant() > 0.0;
}

void requireRotationMatrix(const Eigen::Matrix3d& R, std::string_view where, double tol) {
  if (isRotationMatrix(R, tol)) return;
  std::ostringstream os;
  os << where << ": expected a rotation matrix (orthonormal, det +1, tolerance " << tol << "), ";
  if (!R.allFinite()) {
    os << "got a matrix with non-finite entries";
  } else {
    os << "got max |R^T R - I| = "
       << (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff()
       << " and det = " << R.determinant();
  }
  throw std::invalid_argument(os.str());
}

Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& M) {
  if (!M.allFinite()) {
    throw std::invalid_argument("nearestRotation: expected a finite 3x3 matrix");
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d& V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0.0) U.col(2) = -U.col(2);
  return U * V.transpose();
}

Eigen::Matrix3d inverseRotation(const Eigen::Matrix3d& R_IB) {
  return R_IB.transpose();
}

Eigen::Matrix3d composeRotations(const Eigen::Matrix3d& R_CB, const Eigen::Matrix3d& R_BI) {
  return R_CB * R_BI;
}

Eigen::Vector3d inertialAngularVelocity(const Eigen::Matrix3d& R_IB,
                                        const Eigen::Matrix3d& Rdot_IB) {
  return vee(Rdot_IB * R_IB.transpose());
}

Eigen::Vector3d bodyAngularVelocity(const Eigen::Matrix3d& R_IB, const Eigen::Matrix3d& Rdot_IB) {
  return vee(R_IB.transpose() * Rdot_IB);
}

Eigen::Matrix3d rotationRateFromInertial(const Eigen::Matrix3d& R_IB,
                                         const Eigen::Vector3d& I_omega_IB) {
  return hat(I_omega_IB) * R_IB;
}

Eigen::Matrix3d rotationRateFromBody(const Eigen::Matrix3d& R_IB,
                                     const Eigen::Vector3d& B_omega_IB) {
  return R_IB * hat(B_omega_IB);
}

Eigen::Vector3d composeAngularVelocities(const Eigen::Vector3d& I_omega_IB,
                                         const Eigen::Vector3d& I_omega_BC) {
  return I_omega_IB + I_omega_BC;
}

Eigen::Vector3d composeAngularVelocities(const Eigen::Vector3d& I_omega_IB,
                                         const Eigen::Matrix3d& R_IB,
                                         const Eigen::Vector3d& B_omega_BC) {
  return I_omega_IB + R_IB * B_omega_BC;
}

}  // namespace kinviz
