#pragma once
// The workspace of the dynamics algorithms (rnea.hpp, crba.hpp, aba.hpp): everything they compute
// at one state, per body in the body's own coordinates, plus their results per coordinate.
// Like Data for the kinematics, it is made once from a Model and reused, so the algorithms do
// not allocate.
//
// The algorithms run on the model's moving nodes only (the bodies): each fixed node is welded to
// its nearest moving ancestor, its placement folded into the next body's placement and its mass
// added to that body's inertia (mass fixed to the ground is dropped: it never moves). The
// bodies are made when DynamicsData is constructed; make a new one after changing the model.
//
// Generalized coordinates are the Model's coordinates, in their order; a coordinate that moves
// no node has zero rows in the results. Vectors q, qd, qdd, tau are indexed like
// model.coordinates.

#include <Eigen/Core>
#include <vector>

#include "kinematics/dynamics/articulated_inertia.hpp"
#include "kinematics/dynamics/origin_inertia.hpp"
#include "kinematics/multibody/model.hpp"
#include "kinematics/multibody/node_transform.hpp"
#include "kinematics/spatial/spatial_inertia.hpp"
#include "kinematics/spatial/spatial_vector.hpp"

namespace kinviz {

/// Per-node quantities and per-coordinate results of the dynamics algorithms.
struct DynamicsData {
  explicit DynamicsData(const Model& model);

  /// The moving nodes with their fixed descendants welded on, parents first. bodies[b].parent
  /// is a body index (-1: the inertial frame); the placement is the one on the parent body and
  /// the inertia includes the welded nodes'.
  std::vector<Node> bodies;
  std::vector<int> body_node;  ///< the model node of each body
  /// Each body's inertia (bodies[b].inertia) about its origin, as the algorithms use it.
  std::vector<OriginInertia> inertia;
  /// Each body's inertia as an articulated-body inertia (ABA's start at every call).
  std::vector<ArticulatedInertia> rigid_articulated;

  // Per body, in the body's coordinates.
  std::vector<NodeTransform> X;          ///< placement on the parent at q
  std::vector<Motion> v;                 ///< twist of the node relative to I
  std::vector<Motion> a;                 ///< spatial acceleration (gravity as a base acceleration)
  std::vector<Force> f;                  ///< force the parent exerts through the joint (RNEA)
  std::vector<OriginInertia> composite;  ///< inertia of the body's subtree (CRBA)
  std::vector<Motion> c;                 ///< velocity-product acceleration v x S qd (ABA)
  std::vector<ArticulatedInertia> articulated;  ///< I^A (ABA)
  std::vector<Force> bias;                      ///< p^A (ABA)
  std::vector<Force> U;                         ///< I^A S (ABA)
  std::vector<double> D;                        ///< S^T I^A S (ABA)
  std::vector<double> u;                        ///< tau - S^T p^A (ABA)

  // Results, per coordinate.
  Eigen::VectorXd tau;  ///< rnea
  Eigen::MatrixXd M;    ///< crba (symmetric, both triangles)
  Eigen::VectorXd qdd;  ///< aba
};

}  // namespace kinviz
