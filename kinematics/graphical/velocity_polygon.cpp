#include "kinematics/graphical/velocity_polygon.hpp"

#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz {

namespace {

/// The velocity of the point of link `link` at I_r (a point of the body, moving with it).
Eigen::Vector3d linkPointVelocity(const NodeState& link, const Eigen::Vector3d& I_r) {
  return link.I_v_N + link.I_omega_IN.cross(I_r - link.I_r_ON);
}

}  // namespace

VelocityPolygon velocityPolygon(const Model& model, const Data& data,
                                const PolygonRequest& request) {
  VelocityPolygon out;
  out.vertices = polygonVertices(model, data, request);
  for (PolygonVertex& v : out.vertices)
    v.tip = v.coincident_link < 0
                ? pointState(model, data, v.point).I_v_P
                : linkPointVelocity(frameState(model, data, v.coincident_link), v.I_r_OP);
  forEachPolygonEdge(
      out.vertices, request, [&](VelocityEdge::Kind kind, int from, int to, int link) {
        VelocityEdge e;
        e.kind = kind;
        e.from = from;
        e.to = to;
        e.link = link;
        const PolygonVertex &A = out.vertices[std::size_t(from)],
                            &B = out.vertices[std::size_t(to)];
        e.I_r_AB = B.I_r_OP - A.I_r_OP;
        e.value = kind == VelocityEdge::Kind::Rotation
                      ? Eigen::Vector3d(frameState(model, data, link).I_omega_IN.cross(e.I_r_AB))
                      : Eigen::Vector3d(B.tip - A.tip);
        out.edges.push_back(e);
      });
  return out;
}

}  // namespace kinviz
