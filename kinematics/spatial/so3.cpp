#include "kinematics/spatial/so3.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kinematics/spatial/rotation.hpp"

namespace kinviz {

namespace {

// Below these angles the closed forms lose digits to cancellation; the series are exact to
// double precision there (the first dropped term is < 1e-17 relative).
constexpr double kExpSeriesAngle = 1e-4;
constexpr double kJacobianSeriesAngle = 1e-2;

// sin(t)/t
double sinc(double t) {
  if (t < kExpSeriesAngle) {
    const double t2 = t * t;
    return 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0);
  }
  return std::sin(t) / t;
}

// (1 - cos t)/t^2, written as 2 sin^2(t/2)/t^2 to avoid cancellation.
double oneMinusCosOverT2(double t) {
  if (t < kExpSeriesAngle) {
    const double t2 = t * t;
    return 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0);
  }
  const double s = std::sin(0.5 * t);
  return 2.0 * s * s / (t * t);
}

// (t - sin t)/t^3
double tMinusSinOverT3(double t) {
  if (t < kJacobianSeriesAngle) {
    const double t2 = t * t;
    return 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
  }
  return (t - std::sin(t)) / (t * t * t);
}

// (1 - (t/2) cot(t/2))/t^2
double inverseJacobianCoefficient(double t) {
  if (t < kJacobianSeriesAngle) {
    const double t2 = t * t;
    return 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0;
  }
  const double h = 0.5 * t;
  return (1.0 - h * std::cos(h) / std::sin(h)) / (t * t);
}

}  // namespace

Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi) {
  const double t = phi.norm();
  const Eigen::Matrix3d W = hat(phi);
  return Eigen::Matrix3d::Identity() + sinc(t) * W + oneMinusCosOverT2(t) * (W * W);
}

Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
  requireRotationMatrix(R, "logSO3");
  // sin(t) n = vee(R - R^T)/2 and cos(t) = (tr R - 1)/2.
  const Eigen::Vector3d sinAxis = vee(R);
  const double s = sinAxis.norm();
  const double c = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const double t = std::atan2(s, c);
  if (t < kExpSeriesAngle) {
    // t / sin t = 1 + t^2/6 + 7 t^4/360.
    const double t2 = t * t;
    return (1.0 + t2 / 6.0 + 7.0 * t2 * t2 / 360.0) * sinAxis;
  }
  if (c > -0.5) return (t / s) * sinAxis;
  // Near pi the skew part vanishes; the symmetric part (R + R^T)/2 = c I + (1 - c) n n^T gives
  // the axis up to sign (largest diagonal entry for accuracy), the skew part gives the sign.
  const Eigen::Matrix3d nnT =
      (0.5 * (R + R.transpose()) - c * Eigen::Matrix3d::Identity()) / (1.0 - c);
  int k = 0;
  nnT.diagonal().maxCoeff(&k);
  Eigen::Vector3d n = nnT.col(k) / std::sqrt(std::max(nnT(k, k), 0.0));
  n.normalize();
  if (n.dot(sinAxis) < 0.0) n = -n;
  return t * n;
}

Eigen::Matrix3d leftJacobianSO3(const Eigen::Vector3d& phi) {
  const double t = phi.norm();
  const Eigen::Matrix3d W = hat(phi);
  return Eigen::Matrix3d::Identity() + oneMinusCosOverT2(t) * W + tMinusSinOverT3(t) * (W * W);
}

Eigen::Matrix3d leftJacobianInverseSO3(const Eigen::Vector3d& phi) {
  const double t = phi.norm();
  const Eigen::Matrix3d W = hat(phi);
  return Eigen::Matrix3d::Identity() - 0.5 * W + inverseJacobianCoefficient(t) * (W * W);
}

AngleAxis angleAxisFromRotation(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d phi = logSO3(R);
  const double t = phi.norm();
  AngleAxis out;
  out.angle = t;
  if (t > 0.0) out.axis = phi / t;
  return out;
}

Eigen::Matrix3d rotationFromAngleAxis(double angle, const Eigen::Vector3d& axis) {
  const double n = axis.norm();
  if (!std::isfinite(angle) || !axis.allFinite() || !(n > 0.0)) {
    throw std::invalid_argument(
        "rotationFromAngleAxis: expected a finite angle and a finite nonzero axis");
  }
  return expSO3(angle / n * axis);
}

Eigen::Matrix3d rotationFromAngleAxis(const AngleAxis& aa) {
  return rotationFromAngleAxis(aa.angle, aa.axis);
}

Eigen::Quaterniond canonicalQuaternion(const Eigen::Quaterniond& q) {
  bool flip = q.w() < 0.0;
  if (q.w() == 0.0) {
    for (int i = 0; i < 3; ++i) {
      if (q.vec()(i) != 0.0) {
        flip = q.vec()(i) < 0.0;
        break;
      }
    }
  }
  return flip ? Eigen::Quaterniond(-q.coeffs()) : q;
}

Eigen::Quaterniond quaternionFromRotation(const Eigen::Matrix3d& R) {
  requireRotationMatrix(R, "quaternionFromRotation");
  Eigen::Quaterniond q(R);
  q.normalize();
  return canonicalQuaternion(q);
}

Eigen::Matrix3d rotationFromQuaternion(const Eigen::Quaterniond& q) {
  const double n = q.norm();
  if (!q.coeffs().allFinite() || !(n > 0.0)) {
    throw std::invalid_argument(
        "rotationFromQuaternion: expected a finite quaternion with nonzero norm");
  }
  return Eigen::Quaterniond(q.coeffs() / n).toRotationMatrix();
}

Eigen::Quaterniond quaternionFromRotationVector(const Eigen::Vector3d& phi) {
  const double t = phi.norm();
  const double h = 0.5 * t;
  // sin(t/2)/t = sinc(t/2)/2.
  const Eigen::Vector3d v = 0.5 * sinc(h) * phi;
  return canonicalQuaternion(Eigen::Quaterniond(std::cos(h), v.x(), v.y(), v.z()));
}

}  // namespace kinviz
