#pragma once
// The velocity polygon (velocity image) of a planar mechanism at one instant: from the pole o,
// one vertex per chosen point at the tip of its velocity (o->a is v_A), and each edge a
// relative velocity: ab = v_B - v_A = omega x r_AB for two points of one link (perpendicular
// to AB), or the sliding velocity v_rel from the point of the link under a sliding point to the
// point itself. All from the exact velocities of the evaluation (Data), in I.

#include <Eigen/Core>
#include <vector>

#include "kinematics/graphical/polygon_request.hpp"
#include "kinematics/multibody/data.hpp"

namespace kinviz {

struct VelocityEdge {
  enum class Kind { Rotation, Sliding };
  Kind kind = Kind::Rotation;
  int from = 0, to = 0;  ///< vertex indices: the edge is the vector from tip `from` to tip `to`
  int link = 0;          ///< the link turning (Rotation) or slid along (Sliding)
  Eigen::Vector3d I_r_AB = Eigen::Vector3d::Zero();  ///< from the point of `from` to that of `to`
  /// Rotation: omega x r_AB, the link's angular velocity; Sliding: v_rel, the velocity of the
  /// point relative to the link (v_A - v_A on the link).
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
};

struct VelocityPolygon {
  std::vector<PolygonVertex> vertices;  ///< tip: the point's velocity
  std::vector<VelocityEdge> edges;      ///< per link its points in turn, then the sliding points
};

/// The velocity polygon of `request` at the evaluated instant.
VelocityPolygon velocityPolygon(const Model& model, const Data& data,
                                const PolygonRequest& request);

/// The edges a request makes, before their values: per link its consecutive points (and the
/// last back to the first, three points or more); per sliding point the edge from the link's
/// first listed point to the point under the sliding one (when the link is listed) and the
/// sliding edge. `edge(kind, from, to, link)` is called for each.
template <typename F>
void forEachPolygonEdge(const std::vector<PolygonVertex>& vertices, const PolygonRequest& request,
                        F&& edge) {
  for (const PolygonLink& l : request.links) {
    const std::size_t n = l.points.size();
    for (std::size_t k = 0; k + 1 < n || (n >= 3 && k + 1 == n); ++k)
      edge(VelocityEdge::Kind::Rotation, polygonVertexIndex(vertices, l.points[k]),
           polygonVertexIndex(vertices, l.points[(k + 1) % n]), l.frame);
  }
  for (const SlidingPoint& s : request.sliding) {
    const int under = polygonVertexIndex(vertices, s.point, s.link);
    for (const PolygonLink& l : request.links)
      if (l.frame == s.link && !l.points.empty()) {
        edge(VelocityEdge::Kind::Rotation, polygonVertexIndex(vertices, l.points.front()), under,
             s.link);
        break;
      }
    edge(VelocityEdge::Kind::Sliding, under, polygonVertexIndex(vertices, s.point), s.link);
  }
}

}  // namespace kinviz
