#pragma once
// What the velocity and acceleration polygons of a planar mechanism are drawn of: links, each
// with the points on it in the order the polygon joins them (the link's image), and points
// that slide along a turning link (a slider block's pin in a slotted lever), whose polygons
// add the point of the link under them and the sliding (and Coriolis) parts.

#include <Eigen/Core>
#include <vector>

#include "kinematics/multibody/data.hpp"

namespace kinviz {

/// A link (frame) and points on it (model point indices, each on the link: pointOnLink). The
/// polygon joins them in this order, and the last to the first when there are three or more.
struct PolygonLink {
  int frame = 0;
  std::vector<int> points;
};

/// Point `point` slides along link `link` (a frame): its polygon vertex is reached from the
/// vertex of the link's point under it.
struct SlidingPoint {
  int point = -1;
  int link = 0;
};

struct PolygonRequest {
  std::vector<PolygonLink> links;
  std::vector<SlidingPoint> sliding;
};

/// One vertex of a polygon: a point of the model (coincident_link < 0), or the point of link
/// coincident_link that lies under sliding point `point` at this instant.
struct PolygonVertex {
  int point = -1;
  int coincident_link = -1;
  Eigen::Vector3d I_r_OP = Eigen::Vector3d::Zero();  ///< where the point is, in I
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();     ///< its velocity / acceleration (pole o)
};

/// The vertices of a request, once each, in order: the links' points as they first appear,
/// then per sliding point the point itself (when new) and the link's point under it.
/// `tips` is filled by the polygon (velocity or acceleration).
std::vector<PolygonVertex> polygonVertices(const Model& model, const Data& data,
                                           const PolygonRequest& request);

/// Index of the vertex of `point` (coincident_link -1) or of the link's point under it.
int polygonVertexIndex(const std::vector<PolygonVertex>& vertices, int point,
                       int coincident_link = -1);

}  // namespace kinviz
