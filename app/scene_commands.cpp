#include "app/scene_commands.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/args.hpp"
#include "app/embedded_scenes.hpp"
#include "app/scene_source.hpp"
#include "kinematics/crba.hpp"
#include "kinematics/dynamics_data.hpp"
#include "kinematics/energy.hpp"
#include "kinematics/evaluate.hpp"
#include "kinematics/icr.hpp"
#include "kinematics/rnea.hpp"

namespace kinviz {

namespace {

// check evaluates every animation frame of the time span, but at most this many evenly spaced
// instants (docs/limits.md).
constexpr double kMaxCheckInstants = 100'000;

// Shortest text that reads back as the same double ("-0" printed as "0").
std::string num(double v) {
  if (v == 0.0) v = 0.0;
  if (!std::isfinite(v)) return "null";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string jsonVec(const Eigen::Vector3d& v) {
  return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}

std::string jsonMat(const Eigen::Matrix3d& R) {
  std::string s = "[";
  for (int i = 0; i < 3; ++i) s += (i ? ", " : "") + jsonVec(R.row(i).transpose());
  return s + "]";
}

// A JSON string literal: '"' and '\\' escaped, every control character (NUL included) as
// \u00XX, other bytes (UTF-8) as they are.
std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04X", unsigned(u));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string textVec(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%12.6f %12.6f %12.6f)", v.x() == 0 ? 0.0 : v.x(),
                v.y() == 0 ? 0.0 : v.y(), v.z() == 0 ? 0.0 : v.z());
  return buf;
}

// The dynamics of the evaluated motion: tau = M qdd + h + D qd (the joint forces the scripted
// motion needs, damping included), M, h and the energy. Scenes with inertia and no loops.
struct DynamicsAtT {
  Eigen::VectorXd tau, bias;
  Eigen::MatrixXd M;
  Energy energy;
};

std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data) {
  if (!m.hasInertia() || !m.loops.empty()) return std::nullopt;
  const auto n = Eigen::Index(m.coordinates.size());
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    q(i) = data.q[i].v;
    qd(i) = data.q[i].d;
    qdd(i) = data.q[i].dd;
  }
  DynamicsData dd(m);
  DynamicsAtT out;
  out.tau = rnea(m, dd, q, qd, qdd);
  for (Eigen::Index i = 0; i < n; ++i) out.tau(i) += m.coordinates[i].damping * qd(i);
  out.bias = biasForces(m, dd, q, qd);
  out.M = crba(m, dd, q);
  out.energy = mechanicalEnergy(m, data);
  return out;
}

}  // namespace

int runExamples(const std::vector<std::string>& words) {
  Args args("kinviz examples");
  return runCommand<SceneError>(args, [&] {
    args.parse(words);
    if (args.helpRequested()) {
      std::cout << args.help() << "Lists the built-in example scenes, one line each.\n";
      return 0;
    }
    if (!args.positional().empty()) throw UsageError("examples takes no arguments");
    for (const EmbeddedScene& s : embeddedScenes()) {
      const Scene scene = parseScene(std::string(s.yaml), std::string(s.name) + ".yaml");
      std::printf("%-16s %s\n", std::string(s.name).c_str(),
                  (scene.title.empty() ? scene.description : scene.title).c_str());
    }
    return 0;
  });
}

int runCheck(const std::vector<std::string>& words) {
  Args args("kinviz check SCENE [--set NAME=VALUE ...]");
  args.option("set", "override a parameter or a coordinate's motion", true);
  return runCommand<SceneError>(args, [&] {
    args.parse(words);
    if (args.helpRequested()) {
      std::cout << args.help() << "Validates a scene and prints a summary.\n";
      return 0;
    }
    if (args.positional().size() != 1) throw UsageError("check needs exactly one SCENE");
    const Scene scene = loadScene(args.positional()[0], parseOverrides(args.all("set")));
    const Model& m = scene.model;
    // Every animation frame must evaluate: a loop that cannot close is a scene error.
    {
      Data data(m);
      // In double first: a long span times the frame rate may not fit an int.
      const double wanted = (m.end_time - m.start_time) * scene.fps;
      const int frames =
          wanted >= kMaxCheckInstants ? int(kMaxCheckInstants) : std::max(1, int(wanted));
      for (int k = 0; k <= frames; ++k) {
        try {
          evaluate(m, data, m.start_time + (m.end_time - m.start_time) * k / frames);
        } catch (const LoopError& e) {
          throw SceneError(scene.source, 1, 1,
                           std::string(e.what()) + " (within the scene's time span)");
        }
      }
    }
    int joints = 0;
    for (std::size_t i = 1; i < m.frames.size(); ++i)
      if (m.frames[i].joint_type != JointType::Fixed &&
          m.frames[i].joint_type != JointType::Intermediate)
        ++joints;
    std::printf("%s: ok\n", scene.source.c_str());
    std::printf("  title        %s\n", scene.title.c_str());
    std::printf("  frames       %zu (including I)\n", m.frames.size());
    std::printf("  joints       %d\n", joints);
    for (std::size_t i = 1; i < m.frames.size(); ++i) {
      const Frame& f = m.frames[i];
      std::printf("    %-12s %-12s parent %s\n", f.name.c_str(), jointTypeName(f.joint_type),
                  m.frames[f.parent_frame].name.c_str());
    }
    std::printf("  coordinates  %zu\n", m.coordinates.size());
    static const char* kinds[] = {"constant", "expression", "keyframes",
                                  "solved",   "linked",     "simulated"};
    for (const Coordinate& c : m.coordinates) {
      std::printf("    %-14s %s%s%s\n", c.name.c_str(), kinds[int(c.kind)],
                  c.expression ? ": " : "",
                  c.expression ? std::string(c.expression->text()).c_str() : "");
    }
    std::printf("  degrees of freedom  %d\n", m.degreesOfFreedom());
    std::printf("  loops        %zu (%d equations)\n", m.loops.size(), m.loopEquationCount());
    for (const LoopConstraint& l : m.loops) std::printf("    %s\n", l.name.c_str());
    std::printf("  mobile bases %zu\n", m.bases.size());
    std::printf("  points %zu, vectors %zu, bodies %zu\n", m.points.size(), m.vectors.size(),
                scene.bodies.size());
    std::printf("  time         %g .. %g s at %g frames/s\n", m.start_time, m.end_time, scene.fps);
    return 0;
  });
}

int runEval(const std::vector<std::string>& words) {
  Args args("kinviz eval SCENE --time T [--in FRAME] [--json] [--set NAME=VALUE ...]");
  args.option("time", "time in seconds (default: the scene's start time)")
      .option("in", "express every vector in this frame (default I)")
      .flag("json", "print JSON (schema in docs/eval-json.md)")
      .option("set", "override a parameter or a coordinate's motion", true);
  return runCommand<SceneError>(args, [&] {
    args.parse(words);
    if (args.helpRequested()) {
      std::cout << args.help()
                << "Prints the state at time T: every frame's pose, angular velocity and\n"
                   "acceleration, every point's position, velocity and acceleration, every\n"
                   "vector, and the ICR of every frame in planar motion.\n";
      return 0;
    }
    if (args.positional().size() != 1) throw UsageError("eval needs exactly one SCENE");
    const Scene scene = loadScene(args.positional()[0], parseOverrides(args.all("set")));
    const Model& m = scene.model;
    const double t = args.number("time").value_or(m.start_time);
    int in = 0;
    if (const auto f = args.get("in")) {
      in = m.frameIndex(*f);
      if (in < 0) throw UsageError("--in '" + *f + "' is not a frame of the scene");
    }
    Data data(m);
    evaluate(m, data, t);
    const NodeState F = frameState(m, data, in);
    const Eigen::Matrix3d R_FI = F.R_IN.transpose();
    const auto pos = [&](const Eigen::Vector3d& I_r) -> Eigen::Vector3d {
      return R_FI * (I_r - F.I_r_ON);
    };
    const bool json = args.has("json");
    std::ostringstream os;
    if (json) {
      os << "{\n  \"scene\": " << jsonString(scene.name) << ",\n  \"time\": " << num(t)
         << ",\n  \"expressed_in\": " << jsonString(m.frames[in].name) << ",\n  \"coordinates\": {";
      for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
        const Jet& q = data.q[i];
        os << (i ? ",\n" : "\n") << "    " << jsonString(m.coordinates[i].name)
           << ": {\"q\": " << num(q.v) << ", \"qd\": " << num(q.d) << ", \"qdd\": " << num(q.dd)
           << "}";
      }
      os << "\n  },\n  \"frames\": {";
      for (std::size_t i = 0; i < m.frames.size(); ++i) {
        const NodeState s = frameState(m, data, int(i));
        os << (i ? ",\n" : "\n") << "    " << jsonString(m.frames[i].name) << ": {\n"
           << "      \"position\": " << jsonVec(pos(s.I_r_ON)) << ",\n"
           << "      \"rotation\": " << jsonMat(R_FI * s.R_IN) << ",\n"
           << "      \"angular_velocity\": " << jsonVec(R_FI * s.I_omega_IN) << ",\n"
           << "      \"angular_acceleration\": " << jsonVec(R_FI * s.I_alpha_IN) << ",\n"
           << "      \"velocity\": " << jsonVec(R_FI * s.I_v_N) << ",\n"
           << "      \"acceleration\": " << jsonVec(R_FI * s.I_a_N);
        const Icr icr = planarIcr(s);
        if (scene.show.planar && i > 0) {
          os << ",\n      \"icr\": ";
          if (icr.at_rest)
            os << "{\"at_rest\": true, \"at_infinity\": false}";
          else if (icr.at_infinity)
            os << "{\"at_rest\": false, \"at_infinity\": true, \"direction\": "
               << jsonVec(R_FI * icr.direction) << "}";
          else
            os << "{\"at_rest\": false, \"at_infinity\": false, \"position\": "
               << jsonVec(pos(icr.I_r_OC)) << "}";
        } else if (i > 0) {
          const ScrewAxis ax = screwAxis(s);
          os << ",\n      \"screw_axis\": {\"pure_translation\": "
             << (ax.pure_translation ? "true" : "false")
             << ", \"point\": " << jsonVec(pos(ax.I_r_OA))
             << ", \"direction\": " << jsonVec(R_FI * ax.direction)
             << ", \"pitch\": " << num(ax.pitch) << "}";
        }
        os << "\n    }";
      }
      os << "\n  },\n  \"points\": {";
      for (std::size_t i = 0; i < m.points.size(); ++i) {
        const PointState p = pointState(m, data, int(i));
        os << (i ? ",\n" : "\n") << "    " << jsonString(m.points[i].name)
           << ": {\"position\": " << jsonVec(pos(p.I_r_OP))
           << ", \"velocity\": " << jsonVec(R_FI * p.I_v_P)
           << ", \"acceleration\": " << jsonVec(R_FI * p.I_a_P) << "}";
      }
      os << "\n  },\n  \"vectors\": {";
      for (std::size_t i = 0; i < m.vectors.size(); ++i) {
        const VectorSpec& v = m.vectors[i];
        const int frame = args.get("in") ? in : v.expressed_in;
        const Eigen::Vector3d I_r =
            pointState(m, data, v.to).I_r_OP - pointState(m, data, v.from).I_r_OP;
        const Eigen::Vector3d c = frameState(m, data, frame).R_IN.transpose() * I_r;
        os << (i ? ",\n" : "\n") << "    " << jsonString(v.name)
           << ": {\"from\": " << jsonString(m.points[v.from].name)
           << ", \"to\": " << jsonString(m.points[v.to].name)
           << ", \"in\": " << jsonString(m.frames[frame].name) << ", \"components\": " << jsonVec(c)
           << "}";
      }
      os << "\n  }";
      if (const auto dyn = dynamicsAt(m, data)) {
        const auto perCoordinate = [&](const Eigen::VectorXd& x) {
          std::string out = "{";
          for (std::size_t i = 0; i < m.coordinates.size(); ++i)
            out += (i ? ", " : "") + jsonString(m.coordinates[i].name) + ": " +
                   num(x(Eigen::Index(i)));
          return out + "}";
        };
        os << ",\n  \"dynamics\": {\n    \"tau\": " << perCoordinate(dyn->tau)
           << ",\n    \"mass_matrix\": [";
        for (Eigen::Index r = 0; r < dyn->M.rows(); ++r) {
          os << (r ? ", [" : "[");
          for (Eigen::Index c = 0; c < dyn->M.cols(); ++c)
            os << (c ? ", " : "") << num(dyn->M(r, c));
          os << "]";
        }
        os << "],\n    \"bias\": " << perCoordinate(dyn->bias)
           << ",\n    \"energy\": {\"kinetic\": " << num(dyn->energy.kinetic)
           << ", \"potential\": " << num(dyn->energy.potential)
           << ", \"total\": " << num(dyn->energy.total()) << "}\n  }";
      }
      os << "\n}\n";
    } else {
      os << scene.name << " at t = " << t << " s, vectors expressed in " << m.frames[in].name
         << "\n\ncoordinates" << std::string(12, ' ') << "q            q'           q''\n";
      for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "  %-18s %12.6f %12.6f %12.6f\n",
                      m.coordinates[i].name.c_str(), data.q[i].v, data.q[i].d, data.q[i].dd);
        os << buf;
      }
      os << "\nframes\n";
      for (std::size_t i = 1; i < m.frames.size(); ++i) {
        const NodeState s = frameState(m, data, int(i));
        os << "  " << m.frames[i].name << "\n"
           << "    position              " << textVec(pos(s.I_r_ON)) << "\n"
           << "    angular velocity      " << textVec(R_FI * s.I_omega_IN) << "\n"
           << "    angular acceleration  " << textVec(R_FI * s.I_alpha_IN) << "\n"
           << "    origin velocity       " << textVec(R_FI * s.I_v_N) << "\n"
           << "    origin acceleration   " << textVec(R_FI * s.I_a_N) << "\n";
        const Eigen::Matrix3d R = R_FI * s.R_IN;
        for (int r = 0; r < 3; ++r)
          os << (r == 0 ? "    rotation R_" + m.frames[in].name + m.frames[i].name : std::string())
             << std::string(
                    r == 0
                        ? std::max<int>(
                              1, 22 - 14 - int(m.frames[in].name.size() + m.frames[i].name.size()))
                        : 26,
                    ' ')
             << textVec(R.row(r).transpose()) << "\n";
        if (scene.show.planar) {
          const Icr icr = planarIcr(s);
          os << "    ICR                   "
             << (icr.at_rest       ? "none (at rest)"
                 : icr.at_infinity ? "at infinity (pure translation)"
                                   : textVec(pos(icr.I_r_OC)))
             << "\n";
        }
      }
      if (!m.points.empty())
        os << "\npoints" << std::string(14, ' ') << "position" << std::string(33, ' ') << "velocity"
           << std::string(33, ' ') << "acceleration\n";
      for (std::size_t i = 0; i < m.points.size(); ++i) {
        const PointState p = pointState(m, data, int(i));
        char buf[48];
        std::snprintf(buf, sizeof buf, "  %-6s", m.points[i].name.c_str());
        os << buf << textVec(pos(p.I_r_OP)) << " " << textVec(R_FI * p.I_v_P) << " "
           << textVec(R_FI * p.I_a_P) << "\n";
      }
      if (!m.vectors.empty()) os << "\nvectors\n";
      for (const VectorSpec& v : m.vectors) {
        const int frame = args.get("in") ? in : v.expressed_in;
        const Eigen::Vector3d I_r =
            pointState(m, data, v.to).I_r_OP - pointState(m, data, v.from).I_r_OP;
        char buf[64];
        std::snprintf(buf, sizeof buf, "  %-10s in %-6s", v.name.c_str(),
                      m.frames[frame].name.c_str());
        os << buf << textVec(frameState(m, data, frame).R_IN.transpose() * I_r) << "\n";
      }
      if (const auto dyn = dynamicsAt(m, data)) {
        os << "\ndynamics" << std::string(15, ' ') << "tau          bias (h)\n";
        for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "  %-18s %12.6f %12.6f\n", m.coordinates[i].name.c_str(),
                        dyn->tau(Eigen::Index(i)), dyn->bias(Eigen::Index(i)));
          os << buf;
        }
        char buf[160];
        std::snprintf(buf, sizeof buf, "  energy  T %.6f  V %.6f  E %.6f\n", dyn->energy.kinetic,
                      dyn->energy.potential, dyn->energy.total());
        os << buf;
      }
    }
    std::cout << os.str();
    return 0;
  });
}

}  // namespace kinviz
