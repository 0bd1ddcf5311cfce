#include "kinematics/graphical/acceleration_polygon.hpp"

#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz {

AccelerationPolygon accelerationPolygon(const Model& model, const Data& data,
                                        const PolygonRequest& request) {
  AccelerationPolygon out;
  out.vertices = polygonVertices(model, data, request);
  std::vector<Eigen::Vector3d> velocity(out.vertices.size());
  for (std::size_t i = 0; i < out.vertices.size(); ++i) {
    PolygonVertex& v = out.vertices[i];
    if (v.coincident_link < 0) {
      const PointState p = pointState(model, data, v.point);
      v.tip = p.I_a_P;
      velocity[i] = p.I_v_P;
    } else {
      // The point of the link under the sliding point, moving with the link.
      const NodeState L = frameState(model, data, v.coincident_link);
      const PointState p =
          pointState(model, data, v.coincident_link, L.R_IN.transpose() * (v.I_r_OP - L.I_r_ON));
      v.tip = p.I_a_P;
      velocity[i] = p.I_v_P;
    }
  }
  forEachPolygonEdge(
      out.vertices, request, [&](VelocityEdge::Kind kind, int from, int to, int link) {
        AccelerationEdge e;
        e.kind = kind;
        e.from = from;
        e.to = to;
        e.link = link;
        const PolygonVertex &A = out.vertices[std::size_t(from)],
                            &B = out.vertices[std::size_t(to)];
        e.I_r_AB = B.I_r_OP - A.I_r_OP;
        const NodeState L = frameState(model, data, link);
        if (kind == VelocityEdge::Kind::Rotation) {
          e.first = L.I_omega_IN.cross(L.I_omega_IN.cross(e.I_r_AB));
          e.second = L.I_alpha_IN.cross(e.I_r_AB);
        } else {
          // a_A = a_A(on the link) + 2 omega x v_rel + a_rel (the moving-frame derivative).
          const Eigen::Vector3d v_rel = velocity[std::size_t(to)] - velocity[std::size_t(from)];
          e.first = 2.0 * L.I_omega_IN.cross(v_rel);
          e.second = B.tip - A.tip - e.first;
        }
        out.edges.push_back(e);
      });
  return out;
}

}  // namespace kinviz
