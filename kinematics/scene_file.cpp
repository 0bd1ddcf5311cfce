// YAML scene files -> Scene. Every error names file:line:col (1-based) of the offending node.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "kinematics/did_you_mean.hpp"
#include "kinematics/euler.hpp"
#include "kinematics/evaluate.hpp"
#include "kinematics/rotation.hpp"
#include "kinematics/scene.hpp"
#include "kinematics/yaml_nesting.hpp"

namespace kinviz {

namespace {

// Control characters (a newline or NUL byte inside a quoted name) written as escapes, so that
// every error stays one line of text.
std::string oneLine(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

SceneError::SceneError(std::string file, int line, int column, std::string message)
    : std::runtime_error(oneLine(file) + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": " + oneLine(message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(std::move(message)) {}

namespace {

// Longest name or label (frames, points, vectors, bodies, coordinates, parameters) and longest
// title or description, in bytes (docs/limits.md).
constexpr std::size_t kMaxNameLength = 256;
constexpr std::size_t kMaxTextLength = 4096;
// Deepest nesting of lists and mappings in a scene file (docs/limits.md).
constexpr int kMaxNesting = 64;

// `text` for a one-line message: at most 60 characters, the rest replaced by "...".
std::string excerpt(const std::string& text) {
  return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}

constexpr double kPi = 3.14159265358979323846;

// Reads YAML nodes of one scene, turning every problem into a SceneError at the node's place.
class Reader {
 public:
  Reader(std::string source, const std::vector<Override>& overrides)
      : source_(std::move(source)), overrides_(overrides) {}

  Scene read(const YAML::Node& root);

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    const YAML::Mark m = node.Mark();
    throw SceneError(source_, m.line >= 0 ? m.line + 1 : 1, m.column >= 0 ? m.column + 1 : 1,
                     message);
  }

  void checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
                 const std::string& what) const {
    if (!map.IsMap()) fail(map, what + " must be a mapping of keys to values");
    for (const auto& kv : map) {
      const std::string key = keyName(kv.first, what);
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, "unknown key '" + excerpt(key) + "' in " + what + didYouMean(key, allowed) +
                           "; expected one of: " + list);
      }
    }
  }

  // A mapping key: a plain name, not a list or mapping (which yaml-cpp would only call a "bad
  // conversion").
  std::string keyName(const YAML::Node& key, const std::string& what) const {
    if (!key.IsScalar())
      fail(key, std::string("a key in ") + what + " is a " +
                    (key.IsSequence() ? "list"
                     : key.IsMap()    ? "mapping"
                                      : "null") +
                    ", expected a name");
    return key.Scalar();
  }

  YAML::Node require(const YAML::Node& map, const char* key, const std::string& what) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, what + " needs the key '" + std::string(key) + "'");
    return n;
  }

  std::string text(const YAML::Node& node, const std::string& what,
                   std::size_t max_length = kMaxNameLength) const {
    if (!node.IsScalar()) fail(node, what + " must be a text value");
    if (node.Scalar().size() > max_length)
      fail(node, what + " is " + std::to_string(node.Scalar().size()) +
                     " bytes long, expected at most " + std::to_string(max_length) +
                     " (see docs/limits.md)");
    return node.Scalar();
  }

  // An error in the value of `--set NAME=VALUE`, placed at its column in "NAME=VALUE" (the
  // value's column when the error has none of its own).
  static SceneError overrideError(const std::string& name, const SceneError& e) {
    return SceneError("--set", 1, int(name.size()) + 1 + std::max(1, e.column()), e.message());
  }

  // " (with --set a=1, --set b=2)" when the scene was changed by overrides: an error found in
  // the file may be caused by them.
  std::string overridesNote() const {
    std::string note;
    for (const Override& o : overrides_)
      note += (note.empty() ? " (with --set " : ", --set ") + excerpt(o.name + "=" + o.value);
    return note.empty() ? note : note + ")";
  }

  std::vector<std::string> parameterNames() const {
    std::vector<std::string> names;
    for (const auto& [k, v] : scene_.parameters) names.push_back(k);
    return names;
  }

  // Compiles the scalar node as an expression; errors point at the column inside it.
  Expression expression(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a number or an expression");
    std::string src = node.Scalar();
    // "30 deg" and "30deg" read as degrees.
    const auto degrees = [](std::string& s) {
      for (const char* suffix : {" deg", "deg", "°"}) {
        const std::string suf(suffix);
        if (s.size() > suf.size() && s.compare(s.size() - suf.size(), suf.size(), suf) == 0) {
          s = "(" + s.substr(0, s.size() - suf.size()) + ")*(pi/180)";
          return true;
        }
      }
      return false;
    };
    const bool had_degrees = degrees(src);
    try {
      const auto& params = scene_.parameters;
      return Expression::parseWith(
          src,
          [&params](std::string_view name) -> std::optional<double> {
            const auto it = params.find(name);
            if (it == params.end()) return std::nullopt;
            return it->second;
          },
          parameterNames());
    } catch (const ExpressionError& e) {
      const YAML::Mark m = node.Mark();
      const int quote = node.Tag() == "!" ? 1 : 0;  // quoted scalars start one column later
      const int col = (m.column >= 0 ? m.column + 1 : 1) + quote +
                      (had_degrees ? std::max(0, e.column() - 2) : e.column() - 1);
      throw SceneError(source_, m.line + 1, col,
                       "in " + what + " '" + excerpt(node.Scalar()) + "': " + e.detail());
    }
  }

  // A constant: a number or an expression of parameters (not of t), finite.
  double number(const YAML::Node& node, const std::string& what) const {
    const Expression e = expression(node, what);
    if (e.dependsOnTime()) fail(node, what + " must not depend on time t");
    const double v = e.value(0.0);
    if (!std::isfinite(v)) fail(node, what + " is not a finite number (got " + node.Scalar() + ")");
    return v;
  }

  double positive(const YAML::Node& node, const std::string& what) const {
    const double v = number(node, what);
    if (!(v > 0.0)) fail(node, what + " must be greater than 0");
    return v;
  }

  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence() || (node.size() != 3 && node.size() != 2))
      fail(node, what + " must be a list of 3 numbers [x, y, z] (or 2 for [x, y])");
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < node.size(); ++i)
      v(Eigen::Index(i)) = number(node[i], what + " component " + std::to_string(i + 1));
    return v;
  }

  Axis axis(const YAML::Node& node, const std::string& what) const {
    const std::string a = text(node, what);
    if (a == "x" || a == "X") return Axis::X;
    if (a == "y" || a == "Y") return Axis::Y;
    if (a == "z" || a == "Z") return Axis::Z;
    fail(node, what + " must be x, y or z (got '" + a + "')");
  }

  Eigen::Vector3d axisOrVector(const YAML::Node& node, const std::string& what) const {
    if (node.IsScalar()) return axisVector(axis(node, what));
    const Eigen::Vector3d v = vec3(node, what);
    if (v.norm() < 1e-12) fail(node, what + " must not be the zero vector");
    return v.normalized();
  }

  Rgba color(const YAML::Node& node, const std::string& what) const;
  Eigen::Matrix3d rotation(const YAML::Node& node, const std::string& what) const;

  int frameRef(const YAML::Node& node, const std::string& what) const {
    const std::string name = text(node, what);
    const int i = scene_.model.frameIndex(name);
    if (i < 0) {
      std::vector<std::string> names;
      for (const auto& f : scene_.model.frames) names.push_back(f.name);
      fail(node, what + " '" + name + "' is not a frame" + didYouMean(name, names));
    }
    return i;
  }

  int pointRef(const YAML::Node& node, const std::string& what) const {
    const std::string name = text(node, what);
    const int i = scene_.model.pointIndex(name);
    if (i < 0) {
      std::vector<std::string> names;
      for (const auto& p : scene_.model.points) names.push_back(p.name);
      fail(node, what + " '" + name + "' is not a point" + didYouMean(name, names));
    }
    return i;
  }

  std::vector<int> frameList(const YAML::Node& node, const std::string& what) const {
    std::vector<int> out;
    if (node.IsScalar() && node.Scalar() == "all") {
      for (std::size_t i = 0; i < scene_.model.frames.size(); ++i) out.push_back(int(i));
      return out;
    }
    if (!node.IsSequence()) fail(node, what + " must be a list of frame names (or 'all')");
    for (const auto& n : node) out.push_back(frameRef(n, what));
    return out;
  }

  std::vector<int> pointList(const YAML::Node& node, const std::string& what) const {
    std::vector<int> out;
    if (node.IsScalar() && node.Scalar() == "all") {
      for (std::size_t i = 0; i < scene_.model.points.size(); ++i) out.push_back(int(i));
      return out;
    }
    if (!node.IsSequence()) fail(node, what + " must be a list of point names (or 'all')");
    for (const auto& n : node) out.push_back(pointRef(n, what));
    return out;
  }

  bool boolean(const YAML::Node& node, const std::string& what) const {
    const std::string s = text(node, what);
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
    fail(node, what + " must be true or false (got '" + s + "')");
  }

  void readParameters(const YAML::Node& node);
  void readFrames(const YAML::Node& node);
  void addJoint(const YAML::Node& frame_node, Frame& frame, int parent_node,
                const Eigen::Matrix3d& R, const Eigen::Vector3d& r);
  int addCoordinate(const std::string& name, const YAML::Node& motion, const YAML::Node& where,
                    const std::string& what);
  void applyMotion(Coordinate& c, const YAML::Node& motion, const std::string& what);
  void readPoints(const YAML::Node& node);
  void readVectors(const YAML::Node& node);
  void readBodies(const YAML::Node& node);
  void readLoops(const YAML::Node& node);
  void readShow(const YAML::Node& node);
  void readCamera(const YAML::Node& node);
  void readTime(const YAML::Node& node);
  void resolveFollows();
  void checkMotions(const YAML::Node& root);

  std::string source_;
  const std::vector<Override>& overrides_;
  std::set<std::string> used_overrides_;
  std::set<int> overridden_;  ///< coordinates whose motion comes from --set
  Scene scene_;
  struct PendingFollow {
    int coordinate;
    std::string target;
    YAML::Node where;
  };
  std::vector<PendingFollow> follows_;
  std::vector<YAML::Node> coordinate_nodes_;
  std::vector<YAML::Node> base_nodes_;  ///< the joint node of each mobile base
};

Rgba Reader::color(const YAML::Node& node, const std::string& what) const {
  static const std::map<std::string, Rgba> named = {
      {"blue", {0.22f, 0.45f, 0.80f, 1}},   {"red", {0.85f, 0.22f, 0.20f, 1}},
      {"green", {0.20f, 0.62f, 0.30f, 1}},  {"orange", {0.95f, 0.55f, 0.15f, 1}},
      {"grey", {0.55f, 0.57f, 0.60f, 1}},   {"gray", {0.55f, 0.57f, 0.60f, 1}},
      {"black", {0.10f, 0.10f, 0.12f, 1}},  {"white", {0.96f, 0.96f, 0.96f, 1}},
      {"purple", {0.55f, 0.35f, 0.75f, 1}}, {"yellow", {0.95f, 0.80f, 0.20f, 1}},
      {"teal", {0.15f, 0.60f, 0.60f, 1}},   {"brown", {0.55f, 0.38f, 0.22f, 1}}};
  if (node.IsSequence()) {
    if (node.size() != 3 && node.size() != 4)
      fail(node, what + " must be [r, g, b] or [r, g, b, a] in 0..1, '#rrggbb' or a colour name");
    Rgba c{0, 0, 0, 1};
    for (std::size_t i = 0; i < node.size(); ++i) {
      const double v = number(node[i], what);
      if (v < 0.0 || v > 1.0) fail(node[i], what + " components must be between 0 and 1");
      c[i] = float(v);
    }
    return c;
  }
  const std::string s = text(node, what);
  if (const auto it = named.find(s); it != named.end()) return it->second;
  if (s.size() == 7 && s[0] == '#' &&
      s.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos) {
    const auto hex = [&](int i) { return float(std::stoi(s.substr(i, 2), nullptr, 16)) / 255.f; };
    return {hex(1), hex(3), hex(5), 1.0f};
  }
  std::vector<std::string> names;
  for (const auto& [k, v] : named) names.push_back(k);
  fail(node, what + " '" + s + "' is not a colour" + didYouMean(s, names) +
                 "; expected '#rrggbb', [r, g, b] or a name (blue, red, green, ...)");
}

// rotation: {axis: z, angle: 30 deg} | {euler: zxz, angles: [a, b, c]} | 3x3 rows
Eigen::Matrix3d Reader::rotation(const YAML::Node& node, const std::string& what) const {
  if (node.IsMap()) {
    if (node["axis"]) {
      checkKeys(node, {"axis", "angle"}, what);
      const Eigen::Vector3d a = axisOrVector(node["axis"], what + " axis");
      return Eigen::AngleAxisd(number(require(node, "angle", what), what + " angle"), a)
          .toRotationMatrix();
    }
    checkKeys(node, {"euler", "angles"}, what);
    const YAML::Node seq = require(node, "euler", what);
    const auto s = EulerSequence::parse(text(seq, what + " euler"));
    if (!s)
      fail(seq, what + " euler sequence '" + seq.Scalar() +
                    "' is not valid; expected e.g. zxz, zyx, 'extrinsic xyz'");
    return eulerToRotation(*s, vec3(require(node, "angles", what), what + " angles"));
  }
  fail(node, what + " must be {axis: z, angle: 30 deg} or {euler: zyx, angles: [a, b, c]}");
}

void Reader::readParameters(const YAML::Node& node) {
  scene_.parameters["deg"] = kPi / 180.0;
  if (!node) return;
  if (!node.IsMap()) fail(node, "parameters must be a mapping of names to numbers");
  for (const auto& kv : node) {
    const std::string name = keyName(kv.first, "parameters");
    if (name.size() > kMaxNameLength) text(kv.first, "parameter name");
    if (name == "t" || name == "pi" || name == "e")
      fail(kv.first, "parameter name '" + name + "' is reserved (t, pi and e are built in)");
    const auto over = std::find_if(overrides_.begin(), overrides_.end(),
                                   [&](const Override& o) { return o.name == name; });
    double v;
    if (over != overrides_.end()) {
      used_overrides_.insert(name);
      YAML::Node n(over->value);
      try {
        v = number(n, "--set " + name);
      } catch (const SceneError& e) {
        throw overrideError(name, e);
      }
    } else {
      v = number(kv.second, "parameter '" + name + "'");
    }
    scene_.parameters[name] = v;
  }
}

// motion: number | "expression" | {keyframes: [[t, v], ...], interpolation: cubic}
//       | {follow: base.signal, scale: k, offset: c} | {solve: initial guess}
void Reader::applyMotion(Coordinate& c, const YAML::Node& motion, const std::string& what) {
  if (!motion || motion.IsNull()) {  // no motion given (also a missing list entry): constant
    c.kind = MotionKind::Constant;
    return;
  }
  if (motion.IsScalar()) {
    Expression e = expression(motion, what);
    if (!e.dependsOnTime()) {
      c.kind = MotionKind::Constant;
      c.value = e.value(0.0);
      if (!std::isfinite(c.value)) fail(motion, what + " is not a finite number");
    } else {
      c.kind = MotionKind::Expression;
      c.expression = std::move(e);
    }
    return;
  }
  if (!motion.IsMap())
    fail(motion,
         what + " must be an expression of t, {keyframes: ...}, {follow: ...} or {solve: ...}");
  if (motion["keyframes"]) {
    checkKeys(motion, {"keyframes", "interpolation"}, what);
    const YAML::Node keys = motion["keyframes"];
    if (!keys.IsSequence() || keys.size() == 0)
      fail(keys, what + " keyframes must be a list of [time, value] pairs");
    std::vector<double> times, values;
    for (const auto& k : keys) {
      if (!k.IsSequence() || k.size() != 2) fail(k, what + " keyframe must be [time, value]");
      times.push_back(number(k[0], what + " keyframe time"));
      values.push_back(number(k[1], what + " keyframe value"));
      if (times.size() > 1 && !(times.back() > times[times.size() - 2]))
        fail(k[0], what + " keyframe times must increase");
    }
    Interpolation interp = Interpolation::Cubic;
    if (const YAML::Node i = motion["interpolation"]) {
      const std::string s = text(i, what + " interpolation");
      if (s == "quintic") {
        interp = Interpolation::Quintic;
      } else if (s != "cubic") {
        fail(i, what + " interpolation must be cubic or quintic (got '" + s + "')");
      }
    }
    c.kind = MotionKind::Keyframes;
    c.keyframes = Keyframes(times, values, interp);
    return;
  }
  if (motion["follow"]) {
    checkKeys(motion, {"follow", "scale", "offset"}, what);
    c.kind = MotionKind::Linked;
    if (motion["scale"]) c.link.scale = number(motion["scale"], what + " scale");
    if (motion["offset"]) c.link.offset = number(motion["offset"], what + " offset");
    follows_.push_back({int(&c - scene_.model.coordinates.data()),
                        text(motion["follow"], what + " follow"), motion["follow"]});
    return;
  }
  if (motion["solve"]) {
    checkKeys(motion, {"solve"}, what);
    c.kind = MotionKind::Solved;
    c.value = number(motion["solve"], what + " initial guess");
    return;
  }
  fail(motion, what + " mapping needs one of: keyframes, follow, solve");
}

int Reader::addCoordinate(const std::string& name, const YAML::Node& motion,
                          const YAML::Node& where, const std::string& what) {
  if (scene_.model.coordinateIndex(name) >= 0)
    fail(where, "duplicate coordinate name '" + name + "'");
  scene_.model.coordinates.push_back({});
  coordinate_nodes_.push_back(motion ? motion : where);
  Coordinate& c = scene_.model.coordinates.back();
  c.name = name;
  const auto over = std::find_if(overrides_.begin(), overrides_.end(),
                                 [&](const Override& o) { return o.name == name; });
  if (over != overrides_.end()) {
    used_overrides_.insert(name);
    YAML::Node n(over->value);
    overridden_.insert(int(scene_.model.coordinates.size()) - 1);
    try {
      applyMotion(c, n, "--set " + name);
    } catch (const SceneError& e) {
      throw overrideError(name, e);
    }
  } else {
    applyMotion(c, motion, what);
  }
  return int(scene_.model.coordinates.size()) - 1;
}

namespace {

Node makeNode(const std::string& name, int parent, AxisJoint joint, const Eigen::Vector3d& axis,
              int coordinate) {
  Node n;
  n.name = name;
  n.parent = parent;
  n.joint = joint;
  n.axis = axis;
  n.coordinate = coordinate;
  n.is_frame = false;
  return n;
}

}  // namespace

// Expands the joint of one frame into nodes; the last node carries the frame.
void Reader::addJoint(const YAML::Node& fnode, Frame& frame, int parent_node,
                      const Eigen::Matrix3d& R, const Eigen::Vector3d& r) {
  Model& m = scene_.model;
  const YAML::Node j = fnode["joint"];
  std::string type = "fixed";
  if (j) {
    if (j.IsScalar() && j.Scalar() == "fixed") {
      type = "fixed";
    } else {
      if (!j.IsMap()) fail(j, "joint of frame '" + frame.name + "' must be a mapping with a type");
      type = text(require(j, "type", "joint"), "joint type");
    }
  }
  frame.joint_type = type;
  const std::string what = "joint of frame '" + frame.name + "'";
  // The placement node (fixed), then the joint's elementary nodes.
  std::vector<Node> chain;
  Node placement =
      makeNode(frame.name, parent_node, AxisJoint::Fixed, Eigen::Vector3d::UnitZ(), -1);
  placement.R_placement = R;
  placement.r_placement = r;

  const auto motionList = [&](std::size_t n) {
    std::vector<YAML::Node> out(n);
    const YAML::Node mo = j["motion"];
    if (!mo) return out;
    if (!mo.IsSequence() || mo.size() != n)
      fail(mo, what + " motion must be a list of " + std::to_string(n) + " motions");
    for (std::size_t i = 0; i < n; ++i) out[i] = mo[i];
    return out;
  };
  const auto coordinateNames = [&](std::vector<std::string> defaults) {
    if (const YAML::Node cn = j["coordinates"]) {
      if (!cn.IsSequence() || cn.size() != defaults.size())
        fail(cn,
             what + " coordinates must be a list of " + std::to_string(defaults.size()) + " names");
      for (std::size_t i = 0; i < defaults.size(); ++i)
        defaults[i] = text(cn[i], what + " coordinate name");
    } else {
      for (auto& d : defaults) d = frame.name + "." + d;
    }
    return defaults;
  };
  const auto single = [&](AxisJoint kind, const char* default_coordinate) {
    checkKeys(j, {"type", "axis", "coordinate", "motion"}, what);
    const Eigen::Vector3d axis =
        j["axis"] ? axisOrVector(j["axis"], what + " axis") : Eigen::Vector3d::UnitZ();
    const std::string cname = j["coordinate"] ? text(j["coordinate"], what + " coordinate")
                                              : frame.name + "." + default_coordinate;
    const int c = addCoordinate(cname, j["motion"], j, what + " motion");
    chain.push_back(makeNode(frame.name, -1, kind, axis, c));
  };

  if (type == "fixed") {
    if (j && j.IsMap()) checkKeys(j, {"type"}, what);
  } else if (type == "revolute") {
    single(AxisJoint::Revolute, "angle");
  } else if (type == "prismatic") {
    single(AxisJoint::Prismatic, "position");
  } else if (type == "planar") {
    checkKeys(j, {"type", "coordinates", "motion"}, what);
    const auto names = coordinateNames({"x", "y", "theta"});
    const auto mo = motionList(3);
    chain.push_back(makeNode(frame.name + ".x", -1, AxisJoint::Prismatic, Eigen::Vector3d::UnitX(),
                             addCoordinate(names[0], mo[0], j, what + " motion x")));
    chain.push_back(makeNode(frame.name + ".y", -1, AxisJoint::Prismatic, Eigen::Vector3d::UnitY(),
                             addCoordinate(names[1], mo[1], j, what + " motion y")));
    chain.push_back(makeNode(frame.name, -1, AxisJoint::Revolute, Eigen::Vector3d::UnitZ(),
                             addCoordinate(names[2], mo[2], j, what + " motion theta")));
  } else if (type == "spherical" || type == "free") {
    checkKeys(j, {"type", "sequence", "coordinates", "motion", "intermediate_frames"}, what);
    EulerSequence seq = kTaitBryanZyx;
    if (const YAML::Node s = j["sequence"]) {
      const auto parsed = EulerSequence::parse(text(s, what + " sequence"));
      if (!parsed)
        fail(s, what + " sequence '" + s.Scalar() +
                    "' is not an Euler sequence; expected e.g. zxz, zyx, 'extrinsic xyz'");
      seq = *parsed;
    }
    const bool is_free = type == "free";
    std::vector<std::string> defaults;
    if (is_free) defaults = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) defaults.push_back(std::string("q") + char('1' + i));
    const auto names = coordinateNames(defaults);
    const auto mo = motionList(defaults.size());
    std::size_t k = 0;
    if (is_free) {
      for (; k < 3; ++k)
        chain.push_back(makeNode(frame.name + "." + "xyz"[k], -1, AxisJoint::Prismatic,
                                 Eigen::Vector3d::Unit(Eigen::Index(k)),
                                 addCoordinate(names[k], mo[k], j, what + " motion")));
    }
    // Intrinsic a-b-c: rotate about a, then the new b, then c. Extrinsic a-b-c with angles
    // (q1, q2, q3) equals intrinsic c-b-a with (q3, q2, q1).
    std::array<int, 3> order{0, 1, 2};
    if (!seq.intrinsic) order = {2, 1, 0};
    std::array<int, 3> coords{};
    for (int i = 0; i < 3; ++i)
      coords[i] = addCoordinate(names[k + i], mo[k + i], j, what + " motion");
    const bool show_intermediate = j["intermediate_frames"] &&
                                   boolean(j["intermediate_frames"], what + " intermediate_frames");
    for (int i = 0; i < 3; ++i) {
      const int a = order[i];
      const std::string nname = i == 2 ? frame.name : frame.name + std::string(i + 1, '\'');
      Node n = makeNode(nname, -1, AxisJoint::Revolute, axisVector(seq.axes[a]), coords[a]);
      n.is_frame = show_intermediate && i < 2;
      chain.push_back(n);
    }
  } else if (type == "rolling") {
    // A wheel rolling without slipping along `along` of the parent frame (the ground line),
    // turning about `axis`: travel = -radius * angle for a wheel about +z rolling along +x.
    checkKeys(j, {"type", "radius", "axis", "along", "coordinate", "motion"}, what);
    const double radius = positive(require(j, "radius", what), what + " radius");
    const Eigen::Vector3d axis =
        j["axis"] ? axisOrVector(j["axis"], what + " axis") : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d along =
        j["along"] ? axisOrVector(j["along"], what + " along") : Eigen::Vector3d::UnitX();
    const std::string cname =
        j["coordinate"] ? text(j["coordinate"], what + " coordinate") : frame.name + ".angle";
    const int angle = addCoordinate(cname, j["motion"], j, what + " motion");
    // Contact point at -radius * (axis x along) from the centre: v_centre = omega x
    // r_contact,centre.
    const Eigen::Vector3d down = along.cross(axis);  // from the centre to the contact point
    // v = omega * axis x (centre - contact) = omega * axis x (-down)
    const double sign = axis.cross(-down).dot(along);
    Coordinate travel;
    travel.name = frame.name + ".travel";
    travel.kind = MotionKind::Linked;
    travel.link.coordinate = angle;
    travel.link.scale = sign * radius;
    m.coordinates.push_back(travel);
    coordinate_nodes_.push_back(j);
    chain.push_back(makeNode(frame.name + ".travel", -1, AxisJoint::Prismatic, along,
                             int(m.coordinates.size()) - 1));
    chain.push_back(makeNode(frame.name, -1, AxisJoint::Revolute, axis, angle));
  } else if (type == "diff_drive" || type == "bicycle") {
    MobileBase base;
    base.name = frame.name;
    const bool diff = type == "diff_drive";
    base.kind = diff ? MobileBase::Kind::DiffDrive : MobileBase::Kind::Bicycle;
    if (diff) {
      checkKeys(j, {"type", "wheel_radius", "track", "left", "right", "initial"}, what);
      base.track = positive(require(j, "track", what), what + " track");
      base.input_a = expression(require(j, "left", what), what + " left wheel speed");
      base.input_b = expression(require(j, "right", what), what + " right wheel speed");
    } else {
      checkKeys(j, {"type", "wheel_radius", "wheelbase", "speed", "steering", "initial"}, what);
      base.wheelbase = positive(require(j, "wheelbase", what), what + " wheelbase");
      base.input_a = expression(require(j, "speed", what), what + " speed");
      base.input_b = expression(require(j, "steering", what), what + " steering");
    }
    base.wheel_radius = positive(require(j, "wheel_radius", what), what + " wheel_radius");
    if (j["initial"]) base.initial = vec3(j["initial"], what + " initial [x, y, theta]");
    m.bases.push_back(base);
    base_nodes_.push_back(j);
    const int b = int(m.bases.size()) - 1;
    const char* names[3] = {"x", "y", "theta"};
    for (int i = 0; i < 3; ++i) {
      Coordinate c;
      c.name = frame.name + "." + names[i];
      c.kind = MotionKind::Linked;
      c.link.base = b;
      c.link.signal = i;
      m.coordinates.push_back(c);
      coordinate_nodes_.push_back(j);
      chain.push_back(makeNode(i == 2 ? frame.name : frame.name + "." + names[i], -1,
                               i == 2 ? AxisJoint::Revolute : AxisJoint::Prismatic,
                               Eigen::Vector3d::Unit(i), int(m.coordinates.size()) - 1));
    }
  } else {
    const std::vector<std::string> types = {"fixed",   "revolute",   "prismatic",
                                            "planar",  "spherical",  "free",
                                            "rolling", "diff_drive", "bicycle"};
    fail(j["type"], "unknown joint type '" + type + "'" + didYouMean(type, types) +
                        "; expected one of: fixed, revolute, prismatic, planar, spherical, free, "
                        "rolling, diff_drive, bicycle");
  }

  // Link the chain: placement first, each next node child of the previous.
  if (chain.empty()) {
    placement.is_frame = true;
    m.nodes.push_back(placement);
  } else {
    placement.name = frame.name + ".placement";
    m.nodes.push_back(placement);
    for (auto& n : chain) {
      n.parent = int(m.nodes.size()) - 1;
      m.nodes.push_back(n);
    }
    m.nodes.back().is_frame = true;
    // Intermediate frames of a spherical joint become frames of the scene too.
    for (std::size_t i = m.nodes.size() - chain.size(); i + 1 < m.nodes.size(); ++i) {
      if (m.nodes[i].is_frame && m.frameIndex(m.nodes[i].name) < 0) {
        Frame inter;
        inter.name = m.nodes[i].name;
        inter.label = (frame.label.empty() ? frame.name : frame.label) +
                      m.nodes[i].name.substr(frame.name.size());
        inter.node = int(i);
        inter.parent_frame = frame.parent_frame;
        inter.joint_type = "intermediate";
        m.frames.push_back(inter);
      }
    }
  }
  frame.node = int(m.nodes.size()) - 1;
}

void Reader::readFrames(const YAML::Node& node) {
  Model& m = scene_.model;
  Frame inertial;
  inertial.name = "I";
  inertial.label = "I";
  m.frames.push_back(inertial);
  if (!node) return;
  if (!node.IsSequence()) fail(node, "frames must be a list of frames");
  // Frames may be listed in any order: place each after its parent (a cycle is an error).
  std::vector<YAML::Node> pending(node.begin(), node.end());
  std::set<std::string> names{"I"};
  for (const auto& f : pending) {
    checkKeys(f, {"name", "label", "parent", "position", "rotation", "joint"}, "frame");
    const std::string name = text(require(f, "name", "frame"), "frame name");
    if (!names.insert(name).second) fail(f["name"], "duplicate frame name '" + name + "'");
  }
  // (YAML::Node assignment copies the node's content, so track placement by index instead of
  // erasing from the vector.)
  std::vector<bool> placed(pending.size(), false);
  std::size_t remaining = pending.size();
  while (remaining > 0) {
    bool progress = false;
    for (std::size_t k = 0; k < pending.size(); ++k) {
      if (placed[k]) continue;
      const YAML::Node& f = pending[k];
      const std::string parent = f["parent"] ? text(f["parent"], "frame parent") : "I";
      if (!names.count(parent)) {
        std::vector<std::string> all;
        for (const auto& nm : names)
          if (nm != f["name"].Scalar()) all.push_back(nm);
        fail(f["parent"], "frame '" + f["name"].Scalar() + "' has parent '" + parent +
                              "', which is not a frame" + didYouMean(parent, all));
      }
      const int parent_frame = m.frameIndex(parent);
      if (parent_frame < 0) continue;
      Frame frame;
      frame.name = f["name"].Scalar();
      frame.label = f["label"] ? text(f["label"], "frame label") : frame.name;
      frame.parent_frame = parent_frame;
      const Eigen::Vector3d r = f["position"]
                                    ? vec3(f["position"], "frame '" + frame.name + "' position")
                                    : Eigen::Vector3d::Zero();
      const Eigen::Matrix3d R = f["rotation"]
                                    ? rotation(f["rotation"], "frame '" + frame.name + "' rotation")
                                    : Eigen::Matrix3d::Identity();
      addJoint(f, frame, m.frames[parent_frame].node, R, r);
      m.frames.push_back(frame);
      placed[k] = true;
      --remaining;
      progress = true;
    }
    if (!progress) {
      std::string cycle;
      std::size_t first = pending.size();
      for (std::size_t k = 0; k < pending.size(); ++k) {
        if (placed[k]) continue;
        if (first == pending.size()) first = k;
        cycle += (cycle.empty() ? "'" : ", '") + pending[k]["name"].Scalar() + "'";
      }
      fail(pending[first]["parent"], "frames " + cycle + " form a cycle of parents");
    }
  }
}

void Reader::resolveFollows() {
  Model& m = scene_.model;
  for (const auto& f : follows_) {
    Coordinate& c = m.coordinates[f.coordinate];
    const auto dot = f.target.rfind('.');
    if (dot != std::string::npos) {
      const std::string base = f.target.substr(0, dot), signal = f.target.substr(dot + 1);
      const auto it = std::find_if(m.bases.begin(), m.bases.end(),
                                   [&](const MobileBase& b) { return b.name == base; });
      if (it != m.bases.end()) {
        const auto s = MobileBase::signalByName(it->kind, signal);
        if (!s)
          fail(f.where, "'" + signal + "' is not a signal of mobile base '" + base +
                            (it->kind == MobileBase::Kind::DiffDrive
                                 ? "'; expected x, y, theta, left_wheel, right_wheel"
                                 : "'; expected x, y, theta, rear_wheel, front_wheel, steer"));
        c.link.base = int(it - m.bases.begin());
        c.link.signal = *s;
        continue;
      }
    }
    const int src = m.coordinateIndex(f.target);
    if (src < 0) {
      std::vector<std::string> names;
      for (const auto& co : m.coordinates) names.push_back(co.name);
      for (const auto& b : m.bases) names.push_back(b.name + ".x");
      fail(f.where, "follow '" + f.target + "' is neither a coordinate nor a mobile base signal" +
                        didYouMean(f.target, names));
    }
    if (m.coordinates[src].kind == MotionKind::Linked ||
        m.coordinates[src].kind == MotionKind::Solved)
      fail(f.where, "follow '" + f.target +
                        "': a coordinate may follow only a coordinate with its own motion");
    c.link.coordinate = src;
  }
}

void Reader::readPoints(const YAML::Node& node) {
  if (!node) return;
  if (!node.IsSequence()) fail(node, "points must be a list");
  for (const auto& p : node) {
    checkKeys(p, {"name", "label", "frame", "position"}, "point");
    Point pt;
    pt.name = text(require(p, "name", "point"), "point name");
    if (scene_.model.pointIndex(pt.name) >= 0)
      fail(p["name"], "duplicate point name '" + pt.name + "'");
    pt.label = p["label"] ? text(p["label"], "point label") : pt.name;
    pt.frame = p["frame"] ? frameRef(p["frame"], "point frame") : 0;
    if (p["position"]) pt.position = vec3(p["position"], "point '" + pt.name + "' position");
    scene_.model.points.push_back(pt);
  }
}

void Reader::readVectors(const YAML::Node& node) {
  if (!node) return;
  if (!node.IsSequence()) fail(node, "vectors must be a list");
  for (const auto& v : node) {
    checkKeys(v, {"name", "label", "from", "to", "in"}, "vector");
    VectorSpec vs;
    vs.from = pointRef(require(v, "from", "vector"), "vector start");
    vs.to = pointRef(require(v, "to", "vector"), "vector end");
    const auto& pts = scene_.model.points;
    vs.name =
        v["name"] ? text(v["name"], "vector name") : "r_" + pts[vs.from].name + pts[vs.to].name;
    vs.label = v["label"] ? text(v["label"], "vector label") : vs.name;
    vs.expressed_in = v["in"] ? frameRef(v["in"], "vector frame") : 0;
    scene_.model.vectors.push_back(vs);
  }
}

void Reader::readBodies(const YAML::Node& node) {
  if (!node) return;
  if (!node.IsSequence()) fail(node, "bodies must be a list");
  for (const auto& b : node) {
    checkKeys(b,
              {"name", "frame", "shape", "size", "radius", "length", "height", "from", "to",
               "width", "position", "rotation", "color"},
              "body");
    BodySpec body;
    body.frame = frameRef(require(b, "frame", "body"), "body frame");
    body.name = b["name"] ? text(b["name"], "body name") : scene_.model.frames[body.frame].name;
    body.shape = b["shape"] ? text(b["shape"], "body shape") : "box";
    const std::vector<std::string> shapes = {"box",     "cylinder", "sphere",
                                             "capsule", "cone",     "link"};
    if (std::find(shapes.begin(), shapes.end(), body.shape) == shapes.end())
      fail(b["shape"], "unknown body shape '" + body.shape + "'" + didYouMean(body.shape, shapes) +
                           "; expected box, cylinder, sphere, capsule, cone or link");
    const std::string what = "body '" + body.name + "'";
    if (body.shape == "link") {
      body.from = b["from"] ? vec3(b["from"], what + " from") : Eigen::Vector3d::Zero();
      body.to = vec3(require(b, "to", what), what + " to");
      body.width = b["width"] ? positive(b["width"], what + " width") : 0.08;
    } else if (body.shape == "box") {
      body.size = b["size"] ? vec3(b["size"], what + " size") : Eigen::Vector3d(0.2, 0.2, 0.2);
      if (body.size.minCoeff() <= 0.0) fail(b["size"], what + " size must be positive");
    } else {
      const double radius = positive(require(b, "radius", what), what + " radius");
      double length = radius;
      if (body.shape != "sphere") {
        const YAML::Node l = b["length"] ? b["length"] : b["height"];
        if (!l) fail(b, what + " needs the key 'length'");
        length = positive(l, what + " length");
      }
      body.size = Eigen::Vector3d(radius, radius, length);
    }
    if (b["position"]) body.offset = vec3(b["position"], what + " position");
    if (b["rotation"]) body.R = rotation(b["rotation"], what + " rotation");
    if (b["color"]) body.color = color(b["color"], what + " color");
    scene_.bodies.push_back(body);
  }
}

void Reader::readLoops(const YAML::Node& node) {
  if (!node) return;
  if (!node.IsSequence()) fail(node, "loops must be a list");
  for (const auto& l : node) {
    checkKeys(l, {"name", "a", "b", "components"}, "loop");
    LoopConstraint loop;
    loop.name = l["name"] ? text(l["name"], "loop name")
                          : "loop" + std::to_string(scene_.model.loops.size() + 1);
    const auto end = [&](const char* key, int& frame, Eigen::Vector3d& p) {
      const YAML::Node e = require(l, key, "loop '" + loop.name + "'");
      checkKeys(e, {"frame", "position"}, "loop end");
      frame = frameRef(require(e, "frame", "loop end"), "loop end frame");
      if (e["position"]) p = vec3(e["position"], "loop end position");
    };
    end("a", loop.frame_a, loop.a);
    end("b", loop.frame_b, loop.b);
    if (const YAML::Node c = l["components"]) {
      if (!c.IsSequence() || c.size() == 0) fail(c, "loop components must be a list of x, y, z");
      loop.components.clear();
      for (const auto& k : c) loop.components.push_back(axisIndex(axis(k, "loop component")));
    }
    scene_.model.loops.push_back(loop);
  }
  const int eq = scene_.model.loopEquationCount(), unknown = scene_.model.solvedCount();
  if (eq != unknown)
    fail(node, "the loops give " + std::to_string(eq) + " equations but " +
                   std::to_string(unknown) +
                   " coordinates are marked {solve: ...}; they must be equal");
}

void Reader::readShow(const YAML::Node& node) {
  DisplaySpec& s = scene_.show;
  if (!node) {
    for (std::size_t i = 0; i < scene_.model.frames.size(); ++i) s.frames.push_back(int(i));
    return;
  }
  checkKeys(node,
            {"frames", "frame_size", "labels", "vectors", "points", "velocity", "acceleration",
             "angular_velocity", "velocity_sum", "traces", "icr", "centrodes", "instant_centres",
             "screw_axis", "grid", "scale", "planar"},
            "show");
  if (node["frames"]) s.frames = frameList(node["frames"], "show frames");
  if (node["frame_size"]) s.frame_size = positive(node["frame_size"], "show frame_size");
  if (node["labels"]) s.labels = boolean(node["labels"], "show labels");
  if (node["vectors"]) s.vectors = boolean(node["vectors"], "show vectors");
  if (node["points"]) s.points = pointList(node["points"], "show points");
  if (node["velocity"]) s.velocity = pointList(node["velocity"], "show velocity");
  if (node["acceleration"]) s.acceleration = pointList(node["acceleration"], "show acceleration");
  if (node["angular_velocity"])
    s.angular_velocity = frameList(node["angular_velocity"], "show angular_velocity");
  if (const YAML::Node vs = node["velocity_sum"]) {
    if (!vs.IsSequence()) fail(vs, "show velocity_sum must be a list of {point, base, frame}");
    for (const auto& e : vs) {
      checkKeys(e, {"point", "base", "frame"}, "velocity_sum");
      s.velocity_sums.push_back(
          {pointRef(require(e, "point", "velocity_sum"), "velocity_sum point"),
           pointRef(require(e, "base", "velocity_sum"), "velocity_sum base"),
           frameRef(require(e, "frame", "velocity_sum"), "velocity_sum frame")});
    }
  }
  if (node["traces"]) s.traces = pointList(node["traces"], "show traces");
  if (node["icr"]) s.icr = frameList(node["icr"], "show icr");
  if (const YAML::Node c = node["centrodes"]) {
    if (!c.IsSequence()) fail(c, "show centrodes must be a list of frames or {frame, relative_to}");
    for (const auto& e : c) {
      if (e.IsScalar()) {
        s.centrodes.push_back({frameRef(e, "centrode frame"), 0});
      } else {
        checkKeys(e, {"frame", "relative_to"}, "centrode");
        s.centrodes.push_back(
            {frameRef(require(e, "frame", "centrode"), "centrode frame"),
             e["relative_to"] ? frameRef(e["relative_to"], "centrode relative_to") : 0});
      }
    }
  }
  if (node["instant_centres"])
    s.instant_centres = frameList(node["instant_centres"], "show instant_centres");
  if (node["screw_axis"]) s.screw_axes = frameList(node["screw_axis"], "show screw_axis");
  if (node["grid"]) s.grid = boolean(node["grid"], "show grid");
  if (node["planar"]) s.planar = boolean(node["planar"], "show planar");
  if (const YAML::Node sc = node["scale"]) {
    checkKeys(sc, {"velocity", "acceleration", "angular_velocity", "units"}, "show scale");
    if (const YAML::Node u = sc["units"]) {
      const std::string units = text(u, "show scale units");
      if (units != "world" && units != "pixels")
        fail(u, "show scale units must be world or pixels (got '" + units + "')");
      s.scale_in_pixels = units == "pixels";
    }
    if (sc["velocity"]) s.velocity_scale = positive(sc["velocity"], "velocity scale");
    if (sc["acceleration"])
      s.acceleration_scale = positive(sc["acceleration"], "acceleration scale");
    if (sc["angular_velocity"])
      s.angular_velocity_scale = positive(sc["angular_velocity"], "angular_velocity scale");
  }
}

void Reader::readCamera(const YAML::Node& node) {
  if (!node) return;
  CameraSpec& c = scene_.camera;
  checkKeys(
      node,
      {"projection", "eye", "target", "up", "half_height", "fov", "azimuth", "elevation", "margin"},
      "camera");
  if (const YAML::Node p = node["projection"]) {
    const std::string s = text(p, "camera projection");
    if (s != "orthographic" && s != "perspective")
      fail(p, "camera projection must be orthographic or perspective (got '" + s + "')");
    c.orthographic = s == "orthographic";
  }
  if (node["eye"]) c.eye = vec3(node["eye"], "camera eye");
  if (node["target"]) c.target = vec3(node["target"], "camera target");
  if (node["up"]) c.up = vec3(node["up"], "camera up");
  if (node["half_height"]) c.half_height = positive(node["half_height"], "camera half_height");
  if (node["fov"]) c.fovy_deg = positive(node["fov"], "camera fov (degrees)");
  if (node["azimuth"]) c.azimuth_deg = number(node["azimuth"], "camera azimuth (degrees)");
  if (node["elevation"]) c.elevation_deg = number(node["elevation"], "camera elevation (degrees)");
  if (node["margin"]) c.margin = number(node["margin"], "camera margin");
}

void Reader::readTime(const YAML::Node& node) {
  if (!node) return;
  checkKeys(node, {"start", "end", "fps", "figure", "step"}, "time");
  Model& m = scene_.model;
  if (node["start"]) m.start_time = number(node["start"], "time start");
  if (node["end"]) m.end_time = number(node["end"], "time end");
  if (!(m.end_time > m.start_time)) fail(node, "time end must be after time start");
  if (node["fps"]) scene_.fps = positive(node["fps"], "time fps");
  if (node["step"]) m.integration_step = positive(node["step"], "time step");
  if (const YAML::Node f = node["figure"]) {
    if (f.IsSequence()) {
      for (const auto& t : f) scene_.figure_times.push_back(number(t, "figure time"));
    } else {
      scene_.figure_times.push_back(number(f, "figure time"));
    }
  }
}

// Every motion must be finite over the time span: sample it and name the first bad time.
void Reader::checkMotions(const YAML::Node&) {
  const Model& m = scene_.model;
  const int samples = 64;
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
    const Coordinate& c = m.coordinates[i];
    if (c.kind != MotionKind::Expression) continue;
    for (int k = 0; k <= samples; ++k) {
      const double t = m.start_time + (m.end_time - m.start_time) * k / samples;
      const Jet q = c.expression->evaluate(t);
      if (!std::isfinite(q.v) || !std::isfinite(q.d) || !std::isfinite(q.dd)) {
        std::ostringstream os;
        os << "motion of '" << c.name << "' is not finite at t = " << t << " (value " << q.v
           << ", rate " << q.d << ", acceleration " << q.dd << ")";
        if (overridden_.count(int(i)))
          throw SceneError("--set", 1, int(c.name.size()) + 2, os.str());
        fail(coordinate_nodes_[i], os.str());
      }
    }
  }
  for (std::size_t i = 0; i < m.bases.size(); ++i) {
    const MobileBase& b = m.bases[i];
    for (int k = 0; k <= samples; ++k) {
      const double t = m.start_time + (m.end_time - m.start_time) * k / samples;
      const Jet a = b.input_a.evaluate(t), bb = b.input_b.evaluate(t);
      if (!std::isfinite(a.v + a.d + a.dd + bb.v + bb.d + bb.dd)) {
        std::ostringstream os;
        os << "inputs of mobile base '" << b.name << "' are not finite at t = " << t;
        fail(base_nodes_[i], os.str());
      }
    }
  }
}

Scene Reader::read(const YAML::Node& root) {
  if (!root.IsMap()) fail(root, "a scene file must be a mapping with frames, points, bodies, ...");
  checkKeys(root,
            {"name", "title", "description", "parameters", "time", "frames", "points", "vectors",
             "bodies", "loops", "show", "camera"},
            "the scene");
  scene_.source = source_;
  if (root["name"]) scene_.name = text(root["name"], "name");
  if (root["title"]) scene_.title = text(root["title"], "title", kMaxTextLength);
  if (root["description"])
    scene_.description = text(root["description"], "description", kMaxTextLength);
  readParameters(root["parameters"]);
  readTime(root["time"]);
  readFrames(root["frames"]);
  resolveFollows();
  readPoints(root["points"]);
  readVectors(root["vectors"]);
  readBodies(root["bodies"]);
  readLoops(root["loops"]);
  readShow(root["show"]);
  readCamera(root["camera"]);
  for (const Override& o : overrides_) {
    if (!used_overrides_.count(o.name)) {
      std::vector<std::string> names = parameterNames();
      for (const auto& c : scene_.model.coordinates) names.push_back(c.name);
      // Coordinates computed from others (a mobile base's x, y, theta, a rolling joint's
      // travel) are listed by check but have no motion of their own to replace.
      if (const int c = scene_.model.coordinateIndex(o.name); c >= 0) {
        const Coordinate& coord = scene_.model.coordinates[std::size_t(c)];
        std::string from = "is computed from other coordinates";
        if (coord.link.base >= 0)
          from = "is integrated from the inputs of mobile base '" +
                 scene_.model.bases[std::size_t(coord.link.base)].name + "'";
        else if (coord.link.coordinate >= 0)
          from = "follows coordinate '" +
                 scene_.model.coordinates[std::size_t(coord.link.coordinate)].name + "'";
        throw SceneError("--set", 1, 1,
                         "'" + o.name + "' " + from +
                             " and cannot be set; expected a parameter or a coordinate with "
                             "its own motion");
      }
      throw SceneError("--set", 1, 1,
                       "'" + o.name + "' is neither a parameter nor a coordinate of the scene" +
                           didYouMean(o.name, names));
    }
  }
  checkMotions(root);
  // A loop that cannot close at the start is an input error too: say so now.
  if (!scene_.model.loops.empty()) {
    Data data(scene_.model);
    try {
      evaluate(scene_.model, data, scene_.model.start_time);
    } catch (const LoopError& e) {
      fail(root["loops"], e.what() + overridesNote());
    }
  }
  return scene_;
}

}  // namespace

namespace {

// A SceneError at yaml-cpp's mark, moved onto the text (yaml-cpp may point one past the end).
SceneError errorAt(const std::string& yaml, const std::string& source, const YAML::Mark& mark,
                   const std::string& message) {
  const TextPosition p = clampToText(yaml, {mark.line + 1, mark.column + 1});
  return SceneError(source, p.line, p.column, message);
}

std::string nestingMessage() {
  return "lists and mappings nested more than " + std::to_string(kMaxNesting) +
         " levels deep, expected at most " + std::to_string(kMaxNesting) + " (see docs/limits.md)";
}

}  // namespace

Scene parseScene(const std::string& yaml, const std::string& source,
                 const std::vector<Override>& overrides) {
  if (const auto deep = findExcessNesting(yaml, kMaxNesting))
    throw SceneError(source, deep->line, deep->column, nestingMessage());
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::DeepRecursion& e) {
    throw errorAt(yaml, source, e.mark, nestingMessage());
  } catch (const YAML::ParserException& e) {
    throw errorAt(yaml, source, e.mark, "YAML syntax error: " + e.msg);
  }
  try {
    Scene scene = Reader(source, overrides).read(root);
    return scene;
  } catch (const SceneError& e) {
    if (e.file() != source) throw;
    const TextPosition p = clampToText(yaml, {e.line(), e.column()});
    if (p.line == e.line() && p.column == e.column()) throw;
    throw SceneError(source, p.line, p.column, e.message());
  } catch (const YAML::BadConversion& e) {
    throw errorAt(yaml, source, e.mark,
                  "a value of the wrong kind here (a list or mapping where a single value was "
                  "expected, or the other way round)");
  } catch (const YAML::Exception& e) {
    throw errorAt(yaml, source, e.mark, e.msg);
  }
}

Scene loadSceneFile(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 1, 1, "cannot read the scene file (does it exist?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseScene(ss.str(), path, overrides);
}

}  // namespace kinviz
