#include "kinematics/scene/scene_motion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/multibody/scene_error.hpp"
#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/scene_dynamics.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

// motion: number | "expression" | {keyframes: [[t, v], ...], interpolation: cubic}
//       | {follow: base.signal, scale: k, offset: c} | {solve: initial guess}
MotionDescription readMotion(const YAML::Node& node, const std::string& what, const YamlReader& r) {
  MotionDescription m;
  if (!node) return m;
  m.at = yamlLocation(node);
  m.given = true;
  if (node.IsNull()) return m;  // no motion given (also a missing list entry): constant
  if (node.IsScalar()) {
    m.kind = MotionDescription::Kind::Expression;
    m.expression = r.scalar(node, what);
    return m;
  }
  if (!node.IsMap())
    r.fail(node,
           what + " must be an expression of t, {keyframes: ...}, {follow: ...} or {solve: ...}");
  if (node["keyframes"]) {
    r.checkKeys(node, {"keyframes", "interpolation"}, what);
    const YAML::Node keys = node["keyframes"];
    if (!keys.IsSequence() || keys.size() == 0)
      r.fail(keys, what + " keyframes must be a list of [time, value] pairs");
    for (const auto& k : keys) {
      if (!k.IsSequence() || k.size() != 2) r.fail(k, what + " keyframe must be [time, value]");
      m.keys.push_back(
          {r.scalar(k[0], what + " keyframe time"), r.scalar(k[1], what + " keyframe value")});
    }
    if (const YAML::Node i = node["interpolation"]) {
      const std::string s = r.text(i, what + " interpolation");
      if (s == "quintic") {
        m.interpolation = Interpolation::Quintic;
      } else if (s != "cubic") {
        r.fail(i, what + " interpolation must be cubic or quintic (got '" + s + "')");
      }
    }
    m.kind = MotionDescription::Kind::Keyframes;
    return m;
  }
  if (node["follow"]) {
    r.checkKeys(node, {"follow", "scale", "offset"}, what);
    m.kind = MotionDescription::Kind::Follow;
    m.scale = r.optionalScalar(node["scale"], what + " scale");
    m.offset = r.optionalScalar(node["offset"], what + " offset");
    m.follow = r.name(node["follow"], what + " follow");
    return m;
  }
  if (node["solve"]) {
    r.checkKeys(node, {"solve"}, what);
    m.kind = MotionDescription::Kind::Solve;
    m.expression = r.scalar(node["solve"], what + " initial guess");
    return m;
  }
  if (node["simulate"]) {
    r.checkKeys(node, {"simulate", "rate", "force"}, what);
    readSimulatedMotion(node, m, r);
    return m;
  }
  r.fail(node, what + " mapping needs one of: keyframes, follow, solve, simulate");
}

namespace {

void applyMotion(Coordinate& c, const MotionDescription& motion, const std::string& what,
                 BuildContext& b) {
  switch (motion.kind) {
    case MotionDescription::Kind::None:
      c.kind = MotionKind::Constant;
      return;
    case MotionDescription::Kind::Expression: {
      Expression e = b.expression(motion.expression, what);
      if (!e.dependsOnTime()) {
        c.kind = MotionKind::Constant;
        c.value = e.value(0.0);
        if (!std::isfinite(c.value)) b.fail(motion.at, what + " is not a finite number");
      } else {
        c.kind = MotionKind::Expression;
        c.expression = std::move(e);
      }
      return;
    }
    case MotionDescription::Kind::Keyframes: {
      std::vector<double> times, values;
      for (const auto& k : motion.keys) {
        times.push_back(b.number(k[0], what + " keyframe time"));
        values.push_back(b.number(k[1], what + " keyframe value"));
        if (times.size() > 1 && !(times.back() > times[times.size() - 2]))
          b.fail(k[0].at, what + " keyframe times must increase");
      }
      c.kind = MotionKind::Keyframes;
      try {
        c.keyframes = Keyframes(times, values, motion.interpolation);
      } catch (const std::invalid_argument& e) {  // keys whose spline overflows a double
        b.fail(motion.at, what + " " + e.what());
      }
      return;
    }
    case MotionDescription::Kind::Follow:
      c.kind = MotionKind::Linked;
      if (motion.scale) c.link.scale = b.number(*motion.scale, what + " scale");
      if (motion.offset) c.link.offset = b.number(*motion.offset, what + " offset");
      b.follows.push_back({int(&c - b.scene.model.coordinates.data()), motion.follow});
      return;
    case MotionDescription::Kind::Solve:
      c.kind = MotionKind::Solved;
      c.value = b.number(motion.expression, what + " initial guess");
      return;
    case MotionDescription::Kind::Simulate:
      c.kind = MotionKind::Simulated;
      c.value = b.number(motion.expression, what + " initial value");
      if (motion.rate) c.rate = b.number(*motion.rate, what + " rate");
      if (motion.force)  // compiled once every coordinate exists (it may read them all)
        b.forces.push_back({int(&c - b.scene.model.coordinates.data()), *motion.force, what});
      return;
  }
}

}  // namespace

int addCoordinate(const std::string& name, const MotionDescription& motion,
                  const SourceLocation& where, const std::string& what, BuildContext& b) {
  if (!b.coordinate_names.insert(name).second)
    b.fail(where, "duplicate coordinate name '" + name + "'");
  b.scene.model.coordinates.push_back({});
  b.coordinate_at.push_back(motion.given ? motion.at : where);
  Coordinate& c = b.scene.model.coordinates.back();
  c.name = name;
  if (const Override* over = b.findOverride(name)) {
    b.used_overrides.insert(name);
    MotionDescription m;
    m.kind = MotionDescription::Kind::Expression;
    m.given = true;
    m.expression = SourceText{over->value, {1, 1}, false};
    b.overridden.insert(int(b.scene.model.coordinates.size()) - 1);
    try {
      applyMotion(c, m, "--set " + name, b);
    } catch (const SceneError& e) {
      throw BuildContext::overrideError(name, e);
    }
  } else {
    applyMotion(c, motion, what, b);
  }
  return int(b.scene.model.coordinates.size()) - 1;
}

void resolveFollows(BuildContext& b) {
  Model& m = b.scene.model;
  for (const auto& f : b.follows) {
    Coordinate& c = m.coordinates[f.coordinate];
    const std::string& target = f.target.text;
    const auto dot = target.rfind('.');
    if (dot != std::string::npos) {
      const std::string base = target.substr(0, dot), signal = target.substr(dot + 1);
      const auto it = std::find_if(m.bases.begin(), m.bases.end(),
                                   [&](const MobileBase& mb) { return mb.name == base; });
      if (it != m.bases.end()) {
        const auto s = MobileBase::signalByName(it->kind, signal);
        if (!s)
          b.fail(f.target.at, "'" + signal + "' is not a signal of mobile base '" + base +
                                  (it->kind == MobileBase::Kind::DiffDrive
                                       ? "'; expected x, y, theta, left_wheel, right_wheel"
                                   : it->kind == MobileBase::Kind::Bicycle
                                       ? "'; expected x, y, theta, rear_wheel, front_wheel, steer"
                                       : "'; expected x, y, theta, rear_left_wheel, "
                                         "rear_right_wheel, front_left_wheel, front_right_wheel, "
                                         "steer, steer_left, steer_right"));
        c.link.base = int(it - m.bases.begin());
        c.link.signal = *s;
        continue;
      }
    }
    const int src = m.coordinateIndex(target);
    if (src < 0) {
      std::vector<std::string> names;
      for (const auto& co : m.coordinates) names.push_back(co.name);
      for (const auto& mb : m.bases) names.push_back(mb.name + ".x");
      b.fail(f.target.at, "follow '" + target +
                              "' is neither a coordinate nor a mobile base signal" +
                              didYouMean(target, names));
    }
    const Coordinate& source = m.coordinates[std::size_t(src)];
    if (source.kind == MotionKind::Linked && source.link.coordinate >= 0) {
      // W.carrier, W.travel of a rolling joint: say what they follow, to follow that instead.
      const Coordinate& root = m.coordinates[std::size_t(source.link.coordinate)];
      b.fail(f.target.at, "follow '" + target + "': it follows '" + root.name + "' itself (" +
                              target + " = " + numberWord(source.link.scale) + " * " + root.name +
                              "); a coordinate may follow only a coordinate with its own "
                              "motion, expected follow: " +
                              root.name + " with scale: " + numberWord(source.link.scale));
    }
    if (source.kind == MotionKind::Linked || source.kind == MotionKind::Solved)
      b.fail(f.target.at, "follow '" + target +
                              "': a coordinate may follow only a coordinate with its own motion");
    c.link.coordinate = src;
  }
}

void compileForces(BuildContext& b) {
  for (const PendingForce& f : b.forces)
    b.scene.model.coordinates[f.coordinate].force = b.expression(f.text, f.what + " force", true);
}

// Every motion must be finite over the time span: sample it and name the first bad time.
void checkMotions(const BuildContext& b) {
  const Model& m = b.scene.model;
  const int samples = 64;
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
    const Coordinate& c = m.coordinates[i];
    if (c.kind != MotionKind::Expression) continue;
    for (int k = 0; k <= samples; ++k) {
      const double t = m.start_time + (m.end_time - m.start_time) * k / samples;
      const Jet q = c.expression->evaluate(t);
      if (!std::isfinite(q.v) || !std::isfinite(q.d) || !std::isfinite(q.dd)) {
        std::ostringstream os;
        os << "motion of '" << c.name << "' is not finite at t = " << t << " (value "
           << numberWord(q.v) << ", rate " << numberWord(q.d) << ", acceleration "
           << numberWord(q.dd) << ")";
        if (b.overridden.count(int(i))) {
          std::ostringstream set;
          set << "in --set " << c.name << ": motion is not finite at t = " << t << " (value "
              << numberWord(q.v) << ", rate " << numberWord(q.d) << ", acceleration "
              << numberWord(q.dd) << ")";
          throw SceneError("--set", 1, int(c.name.size()) + 2, set.str());
        }
        b.fail(b.coordinate_at[i], os.str());
      }
    }
  }
  for (std::size_t i = 0; i < m.bases.size(); ++i) {
    const MobileBase& base = m.bases[i];
    for (int k = 0; k <= samples; ++k) {
      const double t = m.start_time + (m.end_time - m.start_time) * k / samples;
      const Jet a = base.input_a.evaluate(t), bb = base.input_b.evaluate(t);
      if (!std::isfinite(a.v + a.d + a.dd + bb.v + bb.d + bb.dd)) {
        std::ostringstream os;
        os << "inputs of mobile base '" << base.name << "' are not finite at t = " << t;
        b.fail(b.base_at[i], os.str());
      }
    }
  }
}

}  // namespace kinviz
