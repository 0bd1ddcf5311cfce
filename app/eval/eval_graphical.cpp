#include "app/eval/eval_graphical.hpp"

#include <cmath>
#include <cstdio>

namespace kinviz {

namespace {

std::string textVec(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%12.6f %12.6f %12.6f)", v.x() == 0 ? 0.0 : v.x(),
                v.y() == 0 ? 0.0 : v.y(), v.z() == 0 ? 0.0 : v.z());
  return buf;
}

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

}  // namespace

std::string polygonVertexKey(const Model& model, const PolygonVertex& v) {
  const std::string& name = model.points[std::size_t(v.point)].name;
  return v.coincident_link < 0 ? name
                               : name + "_on_" + model.frames[std::size_t(v.coincident_link)].name;
}

const char* kennedySourceName(KennedyCentre::Source source) {
  switch (source) {
    case KennedyCentre::Source::Pin:
      return "pin";
    case KennedyCentre::Source::Slider:
      return "slider";
    case KennedyCentre::Source::Rolling:
      return "rolling";
    case KennedyCentre::Source::Kennedy:
      return "kennedy";
    case KennedyCentre::Source::Unknown:
      break;
  }
  return "unknown";
}

void appendEvalGraphicalText(std::ostream& os, const Scene& scene, const Data& data, int in) {
  const Model& m = scene.model;
  const GraphicalSpec& g = scene.graphical;
  const NodeState F = frameState(m, data, in);
  const Eigen::Matrix3d R_FI = F.R_IN.transpose();
  const auto pos = [&](const Eigen::Vector3d& I_r) -> Eigen::Vector3d {
    return R_FI * (I_r - F.I_r_ON);
  };
  const auto frameName = [&](int f) -> const std::string& { return m.frames[std::size_t(f)].name; };
  if (g.hasPolygons()) {
    const VelocityPolygon vp = velocityPolygon(m, data, g.polygons);
    const AccelerationPolygon ap = accelerationPolygon(m, data, g.polygons);
    const auto key = [&](int v) { return polygonVertexKey(m, vp.vertices[std::size_t(v)]); };
    os << "\nvelocity polygon (pole o; vertex = velocity of the point, m/s)\n";
    for (std::size_t v = 0; v < vp.vertices.size(); ++v)
      os << "  " << padded(key(int(v)), 22) << textVec(R_FI * vp.vertices[v].tip) << "\n";
    for (const VelocityEdge& e : vp.edges)
      os << "  " << padded(key(e.from) + "-" + key(e.to), 22)
         << (e.kind == VelocityEdge::Kind::Rotation ? "omega x r " : "v_rel     ")
         << textVec(R_FI * e.value) << "  (" << frameName(e.link) << ")\n";
    os << "\nacceleration polygon (pole o'; vertex = acceleration of the point, m/s^2)\n";
    for (std::size_t v = 0; v < ap.vertices.size(); ++v)
      os << "  " << padded(key(int(v)), 22) << textVec(R_FI * ap.vertices[v].tip) << "\n";
    for (const AccelerationEdge& e : ap.edges) {
      const bool rotation = e.kind == VelocityEdge::Kind::Rotation;
      os << "  " << padded(key(e.from) + "-" + key(e.to), 22)
         << (rotation ? "normal     " : "coriolis   ") << textVec(R_FI * e.first) << "  ("
         << frameName(e.link) << ")\n"
         << "  " << padded("", 22) << (rotation ? "tangential " : "sliding    ")
         << textVec(R_FI * e.second) << "\n";
    }
  }
  if (!g.instant_centres.empty()) {
    const KennedyConstruction k = kennedyConstruction(m, data, g.instant_centres);
    const int n = int(k.bodies.size());
    const auto body = [&](int i) { return frameName(k.bodies[std::size_t(i)]); };
    const auto where = [&](const KennedyCentre& c) {
      return c.at_infinity ? "at infinity, direction " + textVec(R_FI * c.direction)
                           : textVec(pos(c.I_r_OC));
    };
    os << "\nKennedy's construction (" << k.order.size() << " secondary centres found)\n";
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const KennedyCentre& c = k.centre(i, j);
        if (c.source == KennedyCentre::Source::Kennedy) continue;
        os << "  " << padded(body(i) + " " + body(j), 22) << padded(kennedySourceName(c.source), 9)
           << (c.source == KennedyCentre::Source::Unknown ? std::string("not found") : where(c))
           << "\n";
      }
    for (const auto& [i, j] : k.order) {
      const KennedyCentre& c = k.centre(i, j);
      char step[32];
      std::snprintf(step, sizeof step, "%d. ", c.step + 1);
      os << "  " << padded(step + body(i) + " " + body(j), 22) << padded("kennedy", 9) << where(c)
         << "  from " << body(i) << "-" << body(c.k) << "-" << body(j) << " and " << body(i) << "-"
         << body(c.l) << "-" << body(j) << "\n";
    }
    if (n >= 3) {
      os << "  angular velocity ratios (omega / omega of " << body(1) << ")\n";
      for (int j = 2; j < n; ++j) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%12.6f\n", angularVelocityRatio(k, 1, j));
        os << "    " << padded(body(j), 20) << buf;
      }
    }
  }
  if (g.hasCurvature()) {
    const BodyCurvature c = bodyCurvature(m, data, g.curvature_body, g.curvature_points);
    os << "\ncurvature of the motion of " << frameName(g.curvature_body) << "\n";
    if (!c.turning) {
      os << "  it does not turn: no acceleration pole, no inflection circle\n";
      return;
    }
    const auto line = [&](const std::string& what, const std::string& value) {
      os << "  " << padded(what, 22) << value << "\n";
    };
    char buf[64];
    line("instant centre", textVec(pos(c.I_r_OP)));
    line("acceleration pole", textVec(pos(c.I_r_OQ)));
    std::snprintf(buf, sizeof buf, "  diameter %12.6f", c.inflection_diameter);
    line("inflection circle", textVec(pos(c.inflection_centre)) + buf);
    if (c.has_bresse) {
      std::snprintf(buf, sizeof buf, "  diameter %12.6f", c.bresse_diameter);
      line("second Bresse circle", textVec(pos(c.bresse_centre)) + buf);
    } else {
      line("second Bresse circle", "a line (no angular acceleration)");
    }
    for (const PathCurvature& pc : c.points) {
      const std::string what = "centre of curvature " + m.points[std::size_t(pc.point)].name;
      if (pc.at_pole) {
        line(what, "none (the point is at the instant centre)");
      } else if (pc.straight) {
        line(what, "at infinity (on the inflection circle)");
      } else {
        std::snprintf(buf, sizeof buf, "  radius %12.6f", pc.radius);
        line(what, textVec(pos(pc.I_r_OC)) + buf);
      }
    }
  }
}

}  // namespace kinviz
