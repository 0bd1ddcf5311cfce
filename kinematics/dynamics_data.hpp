#pragma once
// The workspace of the dynamics algorithms (rnea.hpp, crba.hpp, aba.hpp): everything they compute
// at one state, per node in the node's own coordinates, plus their results per coordinate.
// Like Data for the kinematics, it is sized once from a Model and reused, so the algorithms do
// not allocate.
//
// Generalized coordinates are the Model's coordinates, in their order; a coordinate that moves
// no node has zero rows in the results. Vectors q, qd, qdd, tau are indexed like
// model.coordinates.

#include <Eigen/Core>
#include <vector>

#include "kinematics/articulated_inertia.hpp"
#include "kinematics/model.hpp"
#include "kinematics/node_transform.hpp"
#include "kinematics/spatial_inertia.hpp"
#include "kinematics/spatial_vector.hpp"

namespace kinviz {

/// Per-node quantities and per-coordinate results of the dynamics algorithms.
struct DynamicsData {
  explicit DynamicsData(const Model& model);

  // Per node, in the node's coordinates.
  std::vector<NodeTransform> X;           ///< placement on the parent at q
  std::vector<Motion> v;                  ///< twist of the node relative to I
  std::vector<Motion> a;                  ///< spatial acceleration (gravity as a base acceleration)
  std::vector<Force> f;                   ///< force the parent exerts through the joint (RNEA)
  std::vector<SpatialInertia> composite;  ///< inertia of the node's subtree (CRBA)
  std::vector<Motion> c;                  ///< velocity-product acceleration v x S qd (ABA)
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
