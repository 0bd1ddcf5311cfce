#include "kinematics/twist.hpp"

#include <stdexcept>
#include <utility>

#include "kinematics/rigid_body.hpp"
#include "kinematics/rotation.hpp"
#include "kinematics/transform.hpp"

namespace kinviz {

namespace {

void requireFinite(const Eigen::Vector3d& v, const char* where, const char* what) {
  if (!v.allFinite()) {
    throw std::invalid_argument(std::string(where) + ": " + what + " must be finite");
  }
}

}  // namespace

Twist::Twist(const Eigen::Vector3d& angular, const Eigen::Vector3d& linear,
             const Eigen::Vector3d& referencePoint, std::string frame, std::string pointName)
    : angular_(angular),
      linear_(linear),
      referencePoint_(referencePoint),
      frame_(std::move(frame)),
      pointName_(std::move(pointName)) {
  requireFinite(angular, "Twist", "angular part");
  requireFinite(linear, "Twist", "linear part");
  requireFinite(referencePoint, "Twist", "reference point");
}

Eigen::Vector3d Twist::velocityAt(const Eigen::Vector3d& r_OQ) const {
  return pointVelocity(linear_, angular_, r_OQ - referencePoint_);
}

Twist Twist::shiftedTo(const Eigen::Vector3d& r_OQ, std::string pointName) const {
  return Twist(angular_, velocityAt(r_OQ), r_OQ, frame_, std::move(pointName));
}

Twist Twist::expressedIn(const Eigen::Matrix3d& R_new_old, std::string frame) const {
  requireRotationMatrix(R_new_old, "Twist::expressedIn");
  return Twist(R_new_old * angular_, R_new_old * linear_, R_new_old * referencePoint_,
               std::move(frame), pointName_);
}

Twist Twist::transformedBy(const Transform& T_new_old, std::string frame) const {
  return Twist(T_new_old.transformDirection(angular_), T_new_old.transformDirection(linear_),
               T_new_old.transformPoint(referencePoint_), std::move(frame), pointName_);
}

Twist composeTwists(const Twist& twist_IB, const Twist& twist_BC) {
  if (twist_IB.frame() != twist_BC.frame()) {
    throw std::invalid_argument(
        "composeTwists: both twists must be expressed in the same frame, got '" + twist_IB.frame() +
        "' and '" + twist_BC.frame() + "'");
  }
  const Eigen::Vector3d& r_OP = twist_IB.referencePoint();
  return Twist(twist_IB.angular() + twist_BC.angular(),
               twist_IB.linear() + twist_BC.velocityAt(r_OP), r_OP, twist_IB.frame(),
               twist_IB.pointName());
}

SpatialAcceleration::SpatialAcceleration(const Eigen::Vector3d& angular,
                                         const Eigen::Vector3d& linear,
                                         const Eigen::Vector3d& referencePoint, std::string frame,
                                         std::string pointName)
    : angular_(angular),
      linear_(linear),
      referencePoint_(referencePoint),
      frame_(std::move(frame)),
      pointName_(std::move(pointName)) {
  requireFinite(angular, "SpatialAcceleration", "angular part");
  requireFinite(linear, "SpatialAcceleration", "linear part");
  requireFinite(referencePoint, "SpatialAcceleration", "reference point");
}

Eigen::Vector3d SpatialAcceleration::accelerationAt(const Eigen::Vector3d& r_OQ,
                                                    const Eigen::Vector3d& omega) const {
  return pointAcceleration(linear_, omega, angular_, r_OQ - referencePoint_);
}

SpatialAcceleration SpatialAcceleration::shiftedTo(const Eigen::Vector3d& r_OQ,
                                                   const Eigen::Vector3d& omega,
                                                   std::string pointName) const {
  requireFinite(omega, "SpatialAcceleration::shiftedTo", "omega");
  return SpatialAcceleration(angular_, accelerationAt(r_OQ, omega), r_OQ, frame_,
                             std::move(pointName));
}

SpatialAcceleration SpatialAcceleration::expressedIn(const Eigen::Matrix3d& R_new_old,
                                                     std::string frame) const {
  requireRotationMatrix(R_new_old, "SpatialAcceleration::expressedIn");
  return SpatialAcceleration(R_new_old * angular_, R_new_old * linear_, R_new_old * referencePoint_,
                             std::move(frame), pointName_);
}

}  // namespace kinviz
