#include "app/commands/scene_commands.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>

#include "app/cli/args.hpp"
#include "app/cli/configuration_options.hpp"
#include "app/cli/time_list.hpp"
#include "app/eval/eval_dynamics.hpp"
#include "app/eval/eval_extras.hpp"
#include "app/eval/eval_table.hpp"
#include "app/eval/eval_terms.hpp"
#include "app/eval/quantities.hpp"
#include "app/io/embedded_scenes.hpp"
#include "app/io/scene_source.hpp"
#include "kinematics/algorithm/energy.hpp"
#include "kinematics/algorithm/icr.hpp"
#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/multibody/evaluate.hpp"

namespace kinviz {

namespace {

// check evaluates every animation frame of the time span, but at most this many evenly spaced
// instants (docs/limits.md).
constexpr double kMaxCheckInstants = 100'000;

std::string textVec(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%12.6f %12.6f %12.6f)", v.x() == 0 ? 0.0 : v.x(),
                v.y() == 0 ? 0.0 : v.y(), v.z() == 0 ? 0.0 : v.z());
  return buf;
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
          std::string sets;
          for (const std::string& set : args.all("set")) sets += ", --set " + set;
          throw SceneError(scene.source, 1, 1,
                           std::string(e.what()) + " (within the scene's time span" + sets + ")");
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
    static const char* kinds[] = {"constant", "expression", "keyframes", "solved",
                                  "linked",   "simulated",  "flown"};
    static_assert(std::size(kinds) == std::size_t(MotionKind::Flown) + 1,
                  "a name for every MotionKind");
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
  Args args(
      "kinviz eval SCENE [--time T | --times A:B:STEP|T1,T2,...] [--in FRAME] [--json | --csv] "
      "[--jacobian POINT|FRAME] [--terms] [--relative-to FRAME|POINT] [--q NAME=VALUE,...] "
      "[--qd ...] [--qdd ...] [--set NAME=VALUE ...]");
  args.option("time", "time in seconds (default: the scene's start time)")
      .option("times",
              "a table of instants: A:B:STEP (A, A+STEP, ... up to B) or T1,T2,...; with --json "
              "one JSON object per line, with --csv one row per instant")
      .option("in", "express every vector in this frame (default I)")
      .flag("json", "print JSON (schema in docs/eval-json.md)")
      .flag("csv", "print CSV: a header of quantity names (docs/plot.md), one row per instant")
      .option("jacobian",
              "also print the Jacobian of this point's velocity or frame's twist with respect to "
              "the independent coordinates' rates")
      .flag("terms",
            "also print the terms of the formulas: each point's velocity and acceleration "
            "split (base, omega x r, relative, Coriolis, ...), E(q) of Euler joints, M, C q' "
            "and G")
      .option("relative-to",
              "split the points' velocities and accelerations relative to this body (a frame, "
              "at its origin) or this point (on its frame); implies --terms")
      .option("q",
              "NAME=VALUE[,NAME=VALUE...]: set coordinates' values at the evaluated time "
              "(units allowed: 40deg)",
              true)
      .option("qd", "NAME=VALUE[,...]: set coordinates' rates at the evaluated time (30deg: deg/s)",
              true)
      .option("qdd", "NAME=VALUE[,...]: set coordinates' accelerations at the evaluated time", true)
      .option("set", "override a parameter, a coordinate's motion or a mobile base's input", true);
  return runCommand<SceneError>(args, [&] {
    args.parse(words);
    if (args.helpRequested()) {
      std::cout << args.help()
                << "Prints the state at time T: every frame's pose, angular velocity and\n"
                   "acceleration, every point's position, velocity and acceleration, every\n"
                   "vector, the ICR of every frame in planar motion, the relative instant\n"
                   "centres the scene lists and the singularity flags (docs/eval-json.md).\n";
      return 0;
    }
    if (args.positional().size() != 1) throw UsageError("eval needs exactly one SCENE");
    if (args.has("json") && args.has("csv"))
      throw UsageError("option --csv: cannot be combined with --json, expected one of them");
    if (args.has("time") && args.has("times"))
      throw UsageError("option --times: cannot be combined with --time, expected one of them");
    std::optional<std::vector<double>> times;
    if (const auto ts = args.get("times")) {
      times = parseTimeList(*ts, "times");
      if (!args.has("json") && !args.has("csv"))
        throw UsageError("option --times: prints a table, expected --json or --csv with it");
    }
    const std::vector<CoordinateSetting> settings =
        parseConfiguration(args.all("q"), args.all("qd"), args.all("qdd"));
    if (!settings.empty() && times)
      throw UsageError("option --times: --q, --qd and --qdd set one instant, expected --time");
    const Scene scene = loadConfiguredScene(args.positional()[0], parseOverrides(args.all("set")),
                                            settings, args.number("time"));
    const Model& m = scene.model;
    int in = 0;
    if (const auto f = args.get("in")) {
      in = m.frameIndex(*f);
      if (in < 0) throw UsageError("--in '" + *f + "' is not a frame of the scene");
    }
    const JacobianTarget jacobian =
        args.get("jacobian") ? jacobianTarget(m, *args.get("jacobian")) : JacobianTarget{};
    TermsRequest terms;
    terms.on = args.has("terms");
    if (const auto r = args.get("relative-to")) terms = termsRequest(m, *r);
    if (times || args.has("csv")) {
      if (!times) times = std::vector<double>{args.number("time").value_or(m.start_time)};
      writeEvalTable(scene, in, args.has("in"), *times,
                     args.has("csv") ? TableFormat::Csv : TableFormat::JsonLines, stdout, jacobian,
                     terms);
      return 0;
    }
    const double t = args.number("time").value_or(m.start_time);
    if (args.has("json")) {
      QuantitySet quantities(scene, in, args.has("in"), jacobian, terms);
      std::vector<double> values;
      quantities.evaluate(t, values);
      std::string out;
      quantities.appendJson(out, values, true);
      std::cout << out;
      return 0;
    }
    Data data(m);
    evaluate(m, data, t);
    const NodeState F = frameState(m, data, in);
    const Eigen::Matrix3d R_FI = F.R_IN.transpose();
    const auto pos = [&](const Eigen::Vector3d& I_r) -> Eigen::Vector3d {
      return R_FI * (I_r - F.I_r_ON);
    };
    std::ostringstream os;
    {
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
      appendEvalExtrasText(os, scene, data, EvalExtras(scene, jacobian), in);
      if (const auto dyn = dynamicsAt(m, data)) {
        os << "\ndynamics" << std::string(15, ' ') << "tau          bias (h)\n";
        for (std::size_t k = 0; k < dyn->coordinates.size(); ++k) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "  %-18s %12.6f %12.6f\n",
                        m.coordinates[std::size_t(dyn->coordinates[k])].name.c_str(),
                        dyn->tau(Eigen::Index(k)), dyn->bias(Eigen::Index(k)));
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
      appendEvalTermsText(os, m, data, terms, in, TextStyle{});
    }
    std::cout << os.str();
    return 0;
  });
}

}  // namespace kinviz
