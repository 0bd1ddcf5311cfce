#include "app/eval/eval_report.hpp"

#include <cstdio>

#include "app/eval/eval_dynamics.hpp"
#include "app/eval/eval_graphical.hpp"
#include "app/eval/eval_text.hpp"
#include "kinematics/algorithm/icr.hpp"
#include "kinematics/algorithm/planar_motion.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/scene/figure/quantity_names.hpp"

namespace kinviz {

namespace {

constexpr double kDegree = 180.0 / 3.14159265358979323846;
constexpr std::size_t kLabel = 26;  // "    angular acceleration  "

}  // namespace

void appendEvalReport(std::ostream& os, const Scene& scene, const Data& data, double t,
                      const EvalReport& r) {
  const Model& m = scene.model;
  const int in = r.in;
  const NodeState F = frameState(m, data, in);
  const Eigen::Matrix3d R_FI = F.R_IN.transpose();
  const auto pos = [&](const Eigen::Vector3d& I_r) -> Eigen::Vector3d {
    return R_FI * (I_r - F.I_r_ON);
  };
  const bool deg = r.style.degrees;
  const double ang = deg ? kDegree : 1.0;
  const std::string a = deg ? "deg" : "rad";
  const std::string& Fn = m.frames[std::size_t(in)].name;
  const auto line = [&](const std::string& label, const Eigen::Vector3d& v,
                        const std::string& unit) {
    os << textLabel("    " + label, kLabel) << textVec(v) << " " << unit << "\n";
  };
  os << scene.name << " at t = " << t << " s, vectors expressed in " << Fn << "\n";
  if (in != 0) {
    // The orientation of the frame of expression, which the per-frame R_FF would hide.
    os << "\n";
    appendTextBlock(os, "frame " + Fn + " in I: rotation R_I" + Fn, F.R_IN, kLabel + 6);
    os << textLabel("position of its origin", kLabel + 6) << textVec(F.I_r_ON) << " m (in I)\n";
  }
  os << "\ncoordinates" << std::string(12, ' ') << "q            q'           q''"
     << (deg ? "   (revolute: deg, deg/s, deg/s^2)" : "") << "\n";
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
    const std::string unit = coordinateUnit(m, int(i));
    const double k = unit == "rad" ? ang : 1.0;
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %-18s %s %s %s", m.coordinates[i].name.c_str(),
                  textNumber(k * data.q[i].v).c_str(), textNumber(k * data.q[i].d).c_str(),
                  textNumber(k * data.q[i].dd).c_str());
    os << buf << (deg && !unit.empty() ? "  " + (unit == "rad" ? a : unit) : std::string()) << "\n";
  }
  os << "\nframes\n";
  for (std::size_t i = 1; i < m.frames.size(); ++i) {
    const NodeState s = frameState(m, data, int(i));
    os << "  " << m.frames[i].name << "\n";
    line("position", pos(s.I_r_ON), "m");
    line("angular velocity", ang * (R_FI * s.I_omega_IN), a + "/s");
    if (in != 0) {
      line("  in I", ang * s.I_omega_IN, a + "/s");
      if (int(i) != in)
        line("  in " + m.frames[i].name, ang * (s.R_IN.transpose() * s.I_omega_IN), a + "/s");
    }
    line("angular acceleration", ang * (R_FI * s.I_alpha_IN), a + "/s^2");
    line("origin velocity", R_FI * s.I_v_N, "m/s");
    line("origin acceleration", R_FI * s.I_a_N, "m/s^2");
    // R_FX; for X = F itself the identity, so R_IF instead.
    if (int(i) == in)
      appendTextBlock(os, "    rotation R_I" + m.frames[i].name, s.R_IN, kLabel);
    else
      appendTextBlock(os, "    rotation R_" + Fn + m.frames[i].name, R_FI * s.R_IN, kLabel);
    const bool in_plane = movesInThePlane(s);
    if (scene.show.planar && !in_plane)
      os << textLabel("    ICR", kLabel)
         << "none: the frame leaves the xy plane of I (the scene is drawn as planar; "
            "show.planar: false\n"
         << textLabel("", kLabel) << "gives its screw axis, below)\n";
    if (scene.show.planar && in_plane) {
      const Icr icr = planarIcr(s);
      os << textLabel("    ICR", kLabel)
         << (icr.at_rest       ? "none (at rest)"
             : icr.at_infinity ? "at infinity (pure translation)"
                               : textVec(pos(icr.I_r_OC)) + " m")
         << "\n";
    } else if (!scene.show.planar || !in_plane) {
      const ScrewAxis ax = screwAxis(s);
      os << textLabel("    screw axis", kLabel);
      if (ax.at_rest) {
        os << "none (at rest)\n";
      } else if (ax.pure_translation) {
        os << "none (pure translation along " << textVec(R_FI * ax.direction) << ")\n";
      } else {
        char pitch[64];
        std::snprintf(pitch, sizeof pitch, ", pitch %.6g m/rad", ax.pitch);
        os << "through " << textVec(pos(ax.I_r_OA)) << " m\n"
           << textLabel("", kLabel) << "along   " << textVec(R_FI * ax.direction) << pitch << "\n";
      }
    }
  }
  if (!m.points.empty())
    os << "\npoints" << std::string(14, ' ') << "position (m)" << std::string(29, ' ')
       << "velocity (m/s)" << std::string(27, ' ') << "acceleration (m/s^2)\n";
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const PointState p = pointState(m, data, int(i));
    char buf[48];
    std::snprintf(buf, sizeof buf, "  %-6s", m.points[i].name.c_str());
    os << buf << textVec(pos(p.I_r_OP)) << " " << textVec(R_FI * p.I_v_P) << " "
       << textVec(R_FI * p.I_a_P) << "\n";
  }
  if (!m.vectors.empty()) os << "\nvectors\n";
  for (const VectorSpec& v : m.vectors) {
    const int frame = r.in_given ? in : v.expressed_in;
    const Eigen::Vector3d I_r =
        pointState(m, data, v.to).I_r_OP - pointState(m, data, v.from).I_r_OP;
    char buf[64];
    std::snprintf(buf, sizeof buf, "  %-10s in %-6s", v.name.c_str(),
                  m.frames[std::size_t(frame)].name.c_str());
    os << buf << textVec(frameState(m, data, frame).R_IN.transpose() * I_r) << " m\n";
  }
  appendEvalExtrasText(os, scene, data, EvalExtras(scene, r.jacobian), in, r.style);
  appendEvalGraphicalText(os, scene, data, in);
  if (const auto dyn = dynamicsAt(m, data)) {
    os << "\ndynamics" << std::string(15, ' ') << "tau          bias (h)\n";
    for (std::size_t k = 0; k < dyn->coordinates.size(); ++k) {
      char buf[160];
      // The coordinate with its joint force as the picture and the plot name it.
      const int c = dyn->coordinates[k];
      const std::string row = m.coordinates[std::size_t(c)].name + " (" +
                              jointForceText(m, scene.show.dynamics.torques, c) + ")";
      std::snprintf(buf, sizeof buf, "  %-18s %s %s\n", row.c_str(),
                    textNumber(dyn->tau(Eigen::Index(k))).c_str(),
                    textNumber(dyn->bias(Eigen::Index(k))).c_str());
      os << buf;
    }
    for (std::size_t l = 0; l < dyn->reactions.size(); ++l) {
      const LoopConstraint& loop = m.loops[l];
      os << "  reaction on " << m.frames[std::size_t(loop.frame_a)].name << " by "
         << m.frames[std::size_t(loop.frame_b)].name << " (" << loop.name << ") "
         << textVec(R_FI * dyn->reactions[l].I_F_a) << " N\n";
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "  energy  T %.6f  V %.6f  E %.6f\n", dyn->energy.kinetic,
                  dyn->energy.potential, dyn->energy.total());
    os << buf;
  }
  appendEvalTermsText(os, m, data, r.terms, in, r.style);
}

}  // namespace kinviz
