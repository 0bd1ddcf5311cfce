#include "kinematics/spatial/spatial_inertia.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace kinviz {

namespace {

// |d|^2 E - d d^T: the rotational inertia of a unit point mass at d about the origin.
Eigen::Matrix3d pointInertia(const Eigen::Vector3d& d) {
  return d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose();
}

}  // namespace

std::optional<std::string> inertiaProblem(double mass, const Eigen::Matrix3d& I_C) {
  std::ostringstream os;
  os.precision(6);
  if (!std::isfinite(mass) || !I_C.allFinite()) return "mass and inertia must be finite numbers";
  if (mass < 0.0) {
    os << "mass " << mass << " is negative; a mass is >= 0 kg";
    return os.str();
  }
  const double scale = I_C.cwiseAbs().maxCoeff();
  const double asym = (I_C - I_C.transpose()).cwiseAbs().maxCoeff();
  if (asym > 1e-12 * scale) {
    os << "inertia tensor is not symmetric (|I - I^T| = " << asym << ")";
    return os.str();
  }
  const Eigen::Vector3d eig =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I_C, Eigen::EigenvaluesOnly)
          .eigenvalues();  // ascending
  const double tol = 1e-12 * std::max(scale, 1e-300);
  if (eig(0) < -tol) {
    os << "inertia tensor is not positive definite (principal moment " << eig(0) << " < 0)";
    return os.str();
  }
  if (eig(0) + eig(1) < eig(2) - tol) {
    os << "inertia tensor violates the triangle inequality: principal moments " << eig(0) << " + "
       << eig(1) << " < " << eig(2);
    return os.str();
  }
  if (mass == 0.0 && scale > 0.0) return "a body with zero mass cannot have rotational inertia";
  return std::nullopt;
}

SpatialInertia::SpatialInertia()
    : mass_(0.0), com_(Eigen::Vector3d::Zero()), I_C_(Eigen::Matrix3d::Zero()) {}

SpatialInertia::SpatialInertia(double mass, const Eigen::Vector3d& N_r_NC,
                               const Eigen::Matrix3d& I_C)
    : mass_(mass), com_(N_r_NC), I_C_(0.5 * (I_C + I_C.transpose())) {
  if (const auto problem = inertiaProblem(mass, I_C)) throw std::invalid_argument(*problem);
  if (!N_r_NC.allFinite()) throw std::invalid_argument("centre of mass must be finite");
}

Eigen::Matrix3d SpatialInertia::rotationalInertiaAtOrigin() const {
  return I_C_ + mass_ * pointInertia(com_);
}

SpatialInertia SpatialInertia::operator+(const SpatialInertia& other) const {
  SpatialInertia out = *this;
  out += other;
  return out;
}

SpatialInertia& SpatialInertia::operator+=(const SpatialInertia& other) {
  const double m = mass_ + other.mass_;
  if (m <= 0.0) return *this;
  const Eigen::Vector3d c = (mass_ * com_ + other.mass_ * other.com_) / m;
  I_C_ += mass_ * pointInertia(com_ - c) + other.I_C_ + other.mass_ * pointInertia(other.com_ - c);
  com_ = c;
  mass_ = m;
  return *this;
}

SpatialInertia SpatialInertia::expressedIn(const Eigen::Matrix3d& R_PN,
                                           const Eigen::Vector3d& P_r_PN) const {
  SpatialInertia out;
  out.mass_ = mass_;
  out.com_ = P_r_PN + R_PN * com_;
  out.I_C_ = R_PN * I_C_ * R_PN.transpose();
  return out;
}

bool SpatialInertia::isApprox(const SpatialInertia& other, double tol) const {
  return std::abs(mass_ - other.mass_) <= tol && (com_ - other.com_).cwiseAbs().maxCoeff() <= tol &&
         (I_C_ - other.I_C_).cwiseAbs().maxCoeff() <= tol;
}

}  // namespace kinviz
