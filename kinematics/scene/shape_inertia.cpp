#include "kinematics/scene/shape_inertia.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "kinematics/scene/mesh/triangle_mesh.hpp"

namespace kinviz {

namespace {

constexpr double kPi = std::numbers::pi;

// I_C of a solid cylinder of mass m, radius r and length l along z, centred.
Eigen::Matrix3d cylinderInertia(double m, double r, double l) {
  const double t = m * (3.0 * r * r + l * l) / 12.0;
  return Eigen::Vector3d(t, t, 0.5 * m * r * r).asDiagonal();
}

}  // namespace

double shapeVolume(const BodySpec& b) {
  const double r = b.size.x(), l = b.size.z();
  if (b.shape == BodyShape::Box) return b.size.prod();
  if (b.shape == BodyShape::Cylinder) return kPi * r * r * l;
  if (b.shape == BodyShape::Sphere) return 4.0 / 3.0 * kPi * r * r * r;
  if (b.shape == BodyShape::Capsule) return kPi * r * r * l + 4.0 / 3.0 * kPi * r * r * r;
  if (b.shape == BodyShape::Cone) return kPi * r * r * l / 3.0;
  if (b.shape == BodyShape::Mesh) {  // open: its bounding box's
    if (!b.mesh) return 0.0;
    if (b.mesh->closed) return meshVolume(*b.mesh);
    return (b.mesh->hi - b.mesh->lo).cast<double>().prod();
  }
  // link: a cylinder of diameter width
  const double w = 0.5 * b.width;
  return kPi * w * w * (b.to - b.from).norm();
}

SpatialInertia shapeInertia(const BodySpec& b, double m) {
  const double r = b.size.x(), l = b.size.z();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();  // in the shape's own coordinates
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d R = b.R;  // shape in frame
  Eigen::Vector3d offset = b.offset;
  if (b.shape == BodyShape::Box) {
    const Eigen::Vector3d s2 = b.size.cwiseProduct(b.size);
    I = (m / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()))
            .asDiagonal();
  } else if (b.shape == BodyShape::Cylinder) {
    I = cylinderInertia(m, r, l);
  } else if (b.shape == BodyShape::Sphere) {
    I = (0.4 * m * r * r) * Eigen::Matrix3d::Identity();
  } else if (b.shape == BodyShape::Capsule) {
    // A cylinder and two hemispheres, the mass split by volume. A hemisphere's centre of mass is
    // 3r/8 from its flat face, its transverse moment about that centre 83/320 m r^2.
    const double vc = kPi * r * r * l, vh = 2.0 / 3.0 * kPi * r * r * r;
    const double mc = m * vc / (vc + 2.0 * vh), mh = m * vh / (vc + 2.0 * vh);
    const double d = 0.5 * l + 3.0 * r / 8.0;
    const double t = 2.0 * mh * (83.0 / 320.0 * r * r + d * d);
    I = cylinderInertia(mc, r, l);
    I.diagonal() += Eigen::Vector3d(t, t, 2.0 * 0.4 * mh * r * r);
  } else if (b.shape == BodyShape::Cone) {
    c = Eigen::Vector3d(0, 0, 0.25 * l);
    const double t = m * (3.0 / 20.0 * r * r + 3.0 / 80.0 * l * l);
    I = Eigen::Vector3d(t, t, 0.3 * m * r * r).asDiagonal();
  } else if (b.shape == BodyShape::Mesh) {
    if (b.mesh) meshInertia(*b.mesh, m, c, I);
  } else {  // link
    const Eigen::Vector3d d = b.to - b.from;
    I = cylinderInertia(m, 0.5 * b.width, d.norm());
    R = b.R *
        (d.norm() > 0.0
             ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix()
             : Eigen::Matrix3d::Identity());
    offset = b.offset + b.R * (0.5 * (b.from + b.to));
  }
  return SpatialInertia(m, c, I).expressedIn(R, offset);
}

}  // namespace kinviz
