#pragma once
// The graphical constructions of `kinviz eval` for scenes with a `graphical:` key
// (kinematics/scene/scene_graphical.hpp): the velocity and acceleration polygons (vertices and
// edges with their parts) and Kennedy's construction of the instant centres (how each was
// found, in which order, from which two lines) with the angular velocity ratios, and the
// curvature of a link's motion (acceleration pole, inflection and second Bresse circles, the
// centres of curvature of its points' paths). One walk,
// walkEvalGraphical, feeds the JSON tree of quantities.cpp; appendEvalGraphicalText writes the
// same numbers as text. docs/eval-json.md describes the keys.

#include <Eigen/Core>
#include <ostream>
#include <string>

#include <cmath>
#include <limits>

#include "kinematics/graphical/acceleration_polygon.hpp"
#include "kinematics/graphical/curvature.hpp"
#include "kinematics/graphical/kennedy_construction.hpp"
#include "kinematics/graphical/velocity_polygon.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {

/// The key of a polygon vertex: the point's name, or "NAME_on_LINK" for the link's point under
/// a sliding point.
std::string polygonVertexKey(const Model& model, const PolygonVertex& v);

/// "pin", "slider", "rolling", "kennedy" or "unknown".
const char* kennedySourceName(KennedyCentre::Source source);

/// Appends "graphical" to the walk of quantities.cpp (its Sink interface) when the scene asks
/// for a construction. `pos` maps a point in I to the frame of expression, R_FI turns vectors.
template <typename Sink, typename Pos>
void walkEvalGraphical(const Scene& scene, const Data& data, const Pos& pos,
                       const Eigen::Matrix3d& R_FI, Sink& sink) {
  const Model& m = scene.model;
  const GraphicalSpec& g = scene.graphical;
  if (!g.hasPolygons() && g.instant_centres.empty() && !g.hasCurvature()) return;
  const auto frameName = [&](int f) -> const std::string& { return m.frames[std::size_t(f)].name; };
  sink.begin("graphical", false);
  if (g.hasPolygons()) {
    const VelocityPolygon vp = velocityPolygon(m, data, g.polygons);
    const AccelerationPolygon ap = accelerationPolygon(m, data, g.polygons);
    const auto edgeKey = [&](int from, int to) {
      return polygonVertexKey(m, vp.vertices[std::size_t(from)]) + "-" +
             polygonVertexKey(m, vp.vertices[std::size_t(to)]);
    };
    sink.begin("velocity_polygon", false);
    sink.begin("vertices", false);
    for (const PolygonVertex& v : vp.vertices) {
      sink.begin(polygonVertexKey(m, v), true);
      sink.vec("position", pos(v.I_r_OP), "m");
      sink.vec("velocity", R_FI * v.tip, "m/s");
      sink.end();
    }
    sink.end();
    sink.begin("edges", false);
    for (const VelocityEdge& e : vp.edges) {
      const bool rotation = e.kind == VelocityEdge::Kind::Rotation;
      sink.begin(edgeKey(e.from, e.to), true);
      sink.text("link", frameName(e.link));
      sink.text("kind", rotation ? "rotation" : "sliding");
      sink.vec("r", R_FI * e.I_r_AB, "m");
      sink.vec(rotation ? "omega_x_r" : "v_rel", R_FI * e.value, "m/s");
      sink.end();
    }
    sink.end();
    sink.end();
    sink.begin("acceleration_polygon", false);
    sink.begin("vertices", false);
    for (const PolygonVertex& v : ap.vertices) {
      sink.begin(polygonVertexKey(m, v), true);
      sink.vec("acceleration", R_FI * v.tip, "m/s²");
      sink.end();
    }
    sink.end();
    sink.begin("edges", false);
    for (const AccelerationEdge& e : ap.edges) {
      const bool rotation = e.kind == VelocityEdge::Kind::Rotation;
      sink.begin(edgeKey(e.from, e.to), true);
      sink.text("link", frameName(e.link));
      sink.text("kind", rotation ? "rotation" : "sliding");
      sink.vec(rotation ? "normal" : "coriolis", R_FI * e.first, "m/s²");
      sink.vec(rotation ? "tangential" : "sliding", R_FI * e.second, "m/s²");
      sink.end();
    }
    sink.end();
    sink.end();
  }
  if (!g.instant_centres.empty()) {
    const KennedyConstruction k = kennedyConstruction(m, data, g.instant_centres);
    const int n = int(k.bodies.size());
    sink.begin("kennedy", false);
    sink.number("found", double(k.order.size()), "");
    sink.begin("centres", false);
    for (int i = 0; i + 1 < n; ++i) {
      sink.begin(frameName(k.bodies[std::size_t(i)]), false);
      for (int j = i + 1; j < n; ++j) {
        const KennedyCentre& c = k.centre(i, j);
        sink.begin(frameName(k.bodies[std::size_t(j)]), true);
        const bool secondary = c.source == KennedyCentre::Source::Kennedy ||
                               c.source == KennedyCentre::Source::Unknown;
        sink.text("source", secondary ? "kennedy" : kennedySourceName(c.source));
        const int found = sink.boolean("found", c.source != KennedyCentre::Source::Unknown);
        const int inf = sink.boolean("at_infinity", c.at_infinity);
        if (secondary) {
          // 1-based order; the two Kennedy lines through the third links via_k and via_l
          // (1-based places in graphical.instant_centres).
          sink.number("step", double(c.step + 1), "");
          sink.number("via_k", double(c.k + 1), "");
          sink.number("via_l", double(c.l + 1), "");
        }
        sink.vec("direction", R_FI * c.direction, "", {{found, 1.0}, {inf, 1.0}});
        sink.vec("position", pos(c.I_r_OC), "m", {{found, 1.0}, {inf, 0.0}});
        sink.end();
      }
      sink.end();
    }
    sink.end();
    if (n >= 3) {
      // omega_j / omega_1 of every further link j, 1 the first link after the ground.
      sink.begin("angular_velocity_ratios", true);
      for (int j = 2; j < n; ++j)
        sink.number(frameName(k.bodies[std::size_t(j)]), angularVelocityRatio(k, 1, j), "");
      sink.end();
    }
    sink.end();
  }
  if (g.hasCurvature()) {
    // Present only when the link turns (a translation has no pole and no circles).
    const BodyCurvature c = bodyCurvature(m, data, g.curvature_body, g.curvature_points);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto when = [&](bool b, double v) { return b ? v : nan; };
    sink.begin("curvature", false);
    sink.text("body", frameName(g.curvature_body));
    const int turning = sink.boolean("turning", c.turning);
    sink.vec("instant_centre", pos(c.I_r_OP), "m", {{turning, 1.0}});
    sink.vec("acceleration_at_centre", R_FI * c.I_a_P, "m/s²", {{turning, 1.0}});
    sink.vec("acceleration_pole", pos(c.I_r_OQ), "m", {{turning, 1.0}});
    sink.begin("inflection_circle", true);
    sink.vec("centre", pos(c.inflection_centre), "m", {{turning, 1.0}});
    sink.number("diameter", when(c.turning, c.inflection_diameter), "m");
    sink.end();
    sink.begin("bresse_circle", true);
    const int bresse = sink.boolean("circle", c.has_bresse);
    sink.vec("centre", pos(c.bresse_centre), "m", {{turning, 1.0}, {bresse, 1.0}});
    sink.number("diameter", when(c.has_bresse, c.bresse_diameter), "m");
    sink.end();
    sink.begin("points", false);
    for (std::size_t p = 0; p < g.curvature_points.size(); ++p) {
      const PathCurvature pc = p < c.points.size() ? c.points[p] : PathCurvature{};
      const bool finite = c.turning && !pc.straight && !pc.at_pole;
      sink.begin(m.points[std::size_t(g.curvature_points[p])].name, true);
      const int straight = sink.boolean("straight", c.turning && pc.straight);
      const int at_pole = sink.boolean("at_instant_centre", c.turning && pc.at_pole);
      sink.vec("centre_of_curvature", pos(pc.I_r_OC), "m",
               {{turning, 1.0}, {straight, 0.0}, {at_pole, 0.0}});
      sink.number("radius", when(finite, pc.radius), "m");
      sink.end();
    }
    sink.end();
    sink.end();
  }
  sink.end();
}

/// The text of `kinviz eval` for the graphical constructions (nothing when there are none).
void appendEvalGraphicalText(std::ostream& os, const Scene& scene, const Data& data, int in);

}  // namespace kinviz
