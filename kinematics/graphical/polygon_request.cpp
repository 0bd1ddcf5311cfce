#include "kinematics/graphical/polygon_request.hpp"

#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz {

std::vector<PolygonVertex> polygonVertices(const Model& model, const Data& data,
                                           const PolygonRequest& request) {
  std::vector<PolygonVertex> out;
  const auto add = [&](int point) {
    if (polygonVertexIndex(out, point) >= 0) return;
    PolygonVertex v;
    v.point = point;
    v.I_r_OP = pointState(model, data, point).I_r_OP;
    out.push_back(v);
  };
  for (const PolygonLink& l : request.links)
    for (const int p : l.points) add(p);
  for (const SlidingPoint& s : request.sliding) {
    add(s.point);
    PolygonVertex v;
    v.point = s.point;
    v.coincident_link = s.link;
    v.I_r_OP = pointState(model, data, s.point).I_r_OP;
    out.push_back(v);
  }
  return out;
}

int polygonVertexIndex(const std::vector<PolygonVertex>& vertices, int point, int coincident_link) {
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (vertices[i].point == point && vertices[i].coincident_link == coincident_link) return int(i);
  return -1;
}

}  // namespace kinviz
