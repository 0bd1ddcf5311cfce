#pragma once
// The acceleration polygon of a planar mechanism at one instant: from the pole o', one vertex
// per chosen point at the tip of its acceleration, and each edge a relative acceleration split
// into its parts: for two points A, B of one link the normal part omega x (omega x r_AB)
// (= -omega^2 r_AB in the plane, towards A) and the tangential part alpha x r_AB; for a point
// sliding along a turning link, from the link's point under it, the Coriolis part
// 2 omega x v_rel and the sliding part a_rel (the acceleration relative to the link). All from
// the exact velocities and accelerations of the evaluation (Data), in I.

#include <Eigen/Core>
#include <vector>

#include "kinematics/graphical/velocity_polygon.hpp"

namespace kinviz {

struct AccelerationEdge {
  VelocityEdge::Kind kind = VelocityEdge::Kind::Rotation;
  int from = 0, to = 0;  ///< vertex indices
  int link = 0;
  Eigen::Vector3d I_r_AB = Eigen::Vector3d::Zero();
  /// Rotation: the two parts of a_B - a_A. first = normal omega x (omega x r_AB), second =
  /// tangential alpha x r_AB. Sliding: first = Coriolis 2 omega x v_rel, second = a_rel.
  Eigen::Vector3d first = Eigen::Vector3d::Zero(), second = Eigen::Vector3d::Zero();
};

struct AccelerationPolygon {
  std::vector<PolygonVertex> vertices;  ///< tip: the point's acceleration
  std::vector<AccelerationEdge> edges;  ///< as the velocity polygon's (forEachPolygonEdge)
};

/// The acceleration polygon of `request` at the evaluated instant.
AccelerationPolygon accelerationPolygon(const Model& model, const Data& data,
                                        const PolygonRequest& request);

}  // namespace kinviz
