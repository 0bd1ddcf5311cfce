#pragma once
// Random kinematic trees with random inertias and states for the dynamics tests: random topology
// (each node's parent drawn among the earlier nodes or the inertial frame), joint types
// (revolute, prismatic, fixed), axes (coordinate axes and general unit vectors), placements
// and physical inertias (sums of point masses, so the triangle inequality holds). Coordinates
// are numbered in a shuffled order, so no algorithm can assume node order = coordinate order.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <random>
#include <string>

#include "kinematics/multibody/model.hpp"

namespace kinviz::testing {

inline Eigen::Vector3d randomVector(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  const Eigen::Vector3d a = randomVector(rng), b = randomVector(rng);
  Eigen::Quaterniond q(a.x(), a.y(), a.z(), b.x());
  if (q.norm() < 1e-3) q = Eigen::Quaterniond::Identity();
  return q.normalized().toRotationMatrix();
}

/// A physical inertia: a few point masses plus a small sphere-like part (positive definite).
inline SpatialInertia randomInertia(std::mt19937& rng) {
  std::uniform_real_distribution<double> mass(0.2, 3.0);
  const double m = mass(rng);
  const Eigen::Vector3d c = randomVector(rng, 0.5);
  Eigen::Matrix3d I = 0.02 * m * Eigen::Matrix3d::Identity();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d d = randomVector(rng, 0.3);
    I += (m / 3.0) * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return SpatialInertia(m, c, I);
}

/// A random tree of `nodes` nodes; every node has mass, the first one a revolute joint. the first
/// one a revolute joint.
inline Model randomTree(std::mt19937& rng, int nodes) {
  Model m;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Node> list;
  int coordinates = 0;
  for (int i = 0; i < nodes; ++i) {
    Node n;
    n.name = "n" + std::to_string(i);
    n.parent = std::uniform_int_distribution<int>(-1, i - 1)(rng);
    if (u(rng) < 0.7) n.R_placement = randomRotation(rng);
    n.r_placement = randomVector(rng, 0.6);
    const double kind = u(rng);
    n.joint = kind < 0.5 || i == 0 ? AxisJoint::Revolute
              : kind < 0.85        ? AxisJoint::Prismatic
                                   : AxisJoint::Fixed;
    n.axis = u(rng) < 0.5 ? Eigen::Vector3d::Unit(std::uniform_int_distribution<int>(0, 2)(rng))
                          : Eigen::Vector3d(randomVector(rng).normalized());
    if (n.joint != AxisJoint::Fixed) n.coordinate = coordinates++;
    n.inertia = randomInertia(rng);
    list.push_back(n);
  }
  // Shuffle the coordinate numbering.
  std::vector<int> perm(coordinates);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  for (Node& n : list)
    if (n.coordinate >= 0) n.coordinate = perm[n.coordinate];
  m.coordinates.resize(coordinates);
  for (int k = 0; k < coordinates; ++k) m.coordinates[k].name = "q" + std::to_string(k);
  m.nodes = list;
  m.frames.push_back({"I", "I", -1, -1, JointType::Fixed});
  m.gravity = randomVector(rng, 10.0);
  return m;
}

/// The model without the mass of nodes welded to the ground (no moving node between them and
/// the inertial frame): the ground carries that weight directly, not through a joint.
inline Model withoutGroundedMass(Model m) {
  std::vector<bool> grounded(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const Node& n = m.nodes[i];
    const bool moves = n.coordinate >= 0 && n.joint != AxisJoint::Fixed;
    grounded[i] = !moves && (n.parent < 0 || grounded[n.parent]);
    if (grounded[i]) m.nodes[i].inertia = SpatialInertia();
  }
  return m;
}

/// A random vector with one entry per coordinate.
inline Eigen::VectorXd randomState(std::mt19937& rng, const Model& m, double scale = 1.0) {
  Eigen::VectorXd x(Eigen::Index(m.coordinates.size()));
  for (Eigen::Index k = 0; k < x.size(); ++k) x(k) = randomVector(rng, scale).x();
  return x;
}

}  // namespace kinviz::testing
