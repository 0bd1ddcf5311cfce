#include "app/commands/scene_commands.hpp"

#include <algorithm>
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
#include "app/eval/eval_report.hpp"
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

// The first at most n bytes of text, not cutting a UTF-8 character.
std::string excerptOf(const std::string& text, std::size_t n) {
  if (text.size() <= n) return text;
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return text.substr(0, n);
}

// check evaluates every animation frame of the time span, but at most this many evenly spaced
// instants (docs/limits.md).
constexpr double kMaxCheckInstants = 100'000;
// and at most this many expression operations over all of them (docs/limits.md).
constexpr double kCheckOperations = 2e7;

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
      const Scene scene = loadScene(std::string(s.name));
      std::printf("%-16s %s\n", std::string(s.name).c_str(),
                  (scene.title.empty() ? scene.description : scene.title).c_str());
    }
    return 0;
  });
}

int runCheck(const std::vector<std::string>& words) {
  Args args("kinviz check SCENE [--set NAME=VALUE ...]");
  args.option("set", "override a parameter or a coordinate's motion", true);
  addPackagePathOption(args);
  return runCommand<SceneError>(args, [&] {
    args.parse(words);
    usePackagePaths(args);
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
      // The instants also shrink with the cost of one: at most kCheckOperations expression
      // operations in all (but always 100 instants), so that a scene of long expressions is
      // checked in well under a second.
      double operations = 1.0;
      for (const Coordinate& c : m.coordinates)
        if (c.expression) operations += double(c.expression->instructionCount());
      const double most =
          std::min(kMaxCheckInstants, std::max(100.0, kCheckOperations / operations));
      const double wanted = (m.end_time - m.start_time) * scene.fps;
      const int frames = wanted >= most ? int(most) : std::max(1, int(wanted));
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
      // An expression is echoed up to 200 bytes (a file may hold one of megabytes).
      std::string text = c.expression ? std::string(c.expression->text()) : "";
      if (text.size() > 200)
        text = excerptOf(text, 197) + "... (" + std::to_string(text.size()) + " bytes)";
      std::printf("    %-14s %s%s%s\n", c.name.c_str(), kinds[int(c.kind)],
                  c.expression ? ": " : "", text.c_str());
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
      "[--qd ...] [--qdd ...] [--angles deg|rad] [--set NAME=VALUE ...]");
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
      .option("angles", "rad|deg: the text's angles and angular rates (default rad)")
      .option("set", "override a parameter, a coordinate's motion or a mobile base's input", true);
  addPackagePathOption(args);
  return runCommand<SceneError>(args, [&] {
    args.parse(words);
    usePackagePaths(args);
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
    bool degrees = false;
    if (const auto a = args.get("angles")) {
      if (*a != "deg" && *a != "rad")
        throw UsageError("option --angles: '" + *a +
                         "' is not a unit of angle, expected deg or rad");
      if (args.has("json") || args.has("csv") || args.has("times"))
        throw UsageError(
            "option --angles: the JSON and CSV are in radians, expected it with the text output "
            "(plots take --units deg)");
      degrees = *a == "deg";
    }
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
    const int in = expressedInFrame(m, args.get("in"));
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
    EvalReport report;
    report.in = in;
    report.in_given = args.has("in");
    report.jacobian = jacobian;
    report.terms = terms;
    report.style.degrees = degrees;
    std::ostringstream os;
    appendEvalReport(os, scene, data, t, report);
    std::cout << os.str();
    return 0;
  });
}

}  // namespace kinviz
