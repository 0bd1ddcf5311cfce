// The inertia of a body's shape against quadrature over a grid of cells inside it.
#include "kinematics/scene/shape_inertia.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "kinematics/scene/scene.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

// Quadrature over a grid of cells inside the shape: mass, centre of mass and I_C.
SpatialInertia quadrature(const BodySpec& b, double mass) {
  const int n = 120;
  const double r = b.size.x(), l = b.size.z();
  const double extent = b.shape == BodyShape::Box       ? 0.5 * b.size.maxCoeff()
                        : b.shape == BodyShape::Capsule ? 0.5 * l + r
                                                        : std::max(r, l);
  const Eigen::Vector3d lo = -Eigen::Vector3d::Constant(extent);
  const Eigen::Vector3d cell = Eigen::Vector3d::Constant(2.0 * extent / n);
  const auto inside = [&](const Eigen::Vector3d& p) {
    switch (b.shape) {
      case BodyShape::Box:
        return (p.cwiseAbs() - 0.5 * b.size).maxCoeff() <= 0.0;
      case BodyShape::Cylinder:
        return p.head<2>().norm() <= r && std::abs(p.z()) <= 0.5 * l;
      case BodyShape::Sphere:
        return p.norm() <= r;
      case BodyShape::Capsule: {
        const double z = std::max(0.0, std::abs(p.z()) - 0.5 * l);
        return p.head<2>().squaredNorm() + z * z <= r * r;
      }
      case BodyShape::Cone:
        return p.z() >= 0.0 && p.z() <= l && p.head<2>().norm() <= r * (1.0 - p.z() / l);
      case BodyShape::Link:
      case BodyShape::Mesh:
        break;
    }
    return false;
  };
  SpatialInertia sum;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d p =
            lo + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
        if (inside(p)) points.push_back(p);
      }
  for (const Eigen::Vector3d& p : points)
    sum +=
        SpatialInertia(mass / double(points.size()), b.R * p + b.offset, Eigen::Matrix3d::Zero());
  return sum;
}

TEST(ShapeInertia, MatchesQuadrature) {
  std::vector<BodySpec> shapes(5);
  shapes[0].shape = BodyShape::Box;
  shapes[0].size = Eigen::Vector3d(0.4, 0.8, 1.2);
  shapes[1].shape = BodyShape::Cylinder;
  shapes[1].size = Eigen::Vector3d(0.3, 0.3, 1.0);
  shapes[2].shape = BodyShape::Sphere;
  shapes[2].size = Eigen::Vector3d(0.7, 0.7, 0.7);
  shapes[3].shape = BodyShape::Capsule;
  shapes[3].size = Eigen::Vector3d(0.3, 0.3, 0.8);
  shapes[4].shape = BodyShape::Cone;
  shapes[4].size = Eigen::Vector3d(0.5, 0.5, 0.9);
  shapes[4].R = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  shapes[4].offset = Eigen::Vector3d(0.2, -0.1, 0.3);
  for (const BodySpec& b : shapes) {
    const SpatialInertia exact = shapeInertia(b, 2.0), sampled = quadrature(b, 2.0);
    const double scale = exact.rotationalInertia().norm();
    EXPECT_EIGEN_NEAR(exact.centreOfMass(), sampled.centreOfMass(), 0.01) << int(b.shape);
    EXPECT_EIGEN_NEAR(exact.rotationalInertia(), sampled.rotationalInertia(), 0.02 * scale)
        << int(b.shape);
  }
  // A link is a cylinder of diameter `width` from `from` to `to`.
  BodySpec link;
  link.shape = BodyShape::Link;
  link.from = Eigen::Vector3d(0.1, 0, 0);
  link.to = Eigen::Vector3d(0.1, 0.8, 0);
  link.width = 0.1;
  BodySpec cylinder;
  cylinder.shape = BodyShape::Cylinder;
  cylinder.size = Eigen::Vector3d(0.05, 0.05, 0.8);
  cylinder.R =
      Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  cylinder.offset = Eigen::Vector3d(0.1, 0.4, 0);
  EXPECT_TRUE(shapeInertia(link, 1.5).isApprox(shapeInertia(cylinder, 1.5), 1e-12));
  EXPECT_NEAR(shapeVolume(link), std::numbers::pi * 0.05 * 0.05 * 0.8, 1e-15);
}

}  // namespace
}  // namespace kinviz
