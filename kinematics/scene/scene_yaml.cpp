// YAML text -> SceneDescription. Every error names file:line:col (1-based) of the offending node.
#include "kinematics/scene/scene_yaml.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/figure/color_names.hpp"
#include "kinematics/scene/figure/label_syntax.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_annotations_yaml.hpp"
#include "kinematics/scene/scene_dynamics_yaml.hpp"
#include "kinematics/scene/scene_panels.hpp"
#include "kinematics/scene/scene_quadrotor.hpp"
#include "kinematics/scene/scene_style_yaml.hpp"

namespace kinviz {

const char* bodyShapeName(BodyShape shape) {
  switch (shape) {
    case BodyShape::Box:
      return "box";
    case BodyShape::Cylinder:
      return "cylinder";
    case BodyShape::Sphere:
      return "sphere";
    case BodyShape::Capsule:
      return "capsule";
    case BodyShape::Cone:
      return "cone";
    case BodyShape::Link:
      return "link";
  }
  return "box";
}

namespace {

// Reads the YAML nodes of one scene into its description, turning every structural problem
// into a SceneError at the node's place.
class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  SceneDescription read(const YAML::Node& root);

 private:
  static SourceLocation location(const YAML::Node& node) {
    const YAML::Mark m = node.Mark();
    return {m.line >= 0 ? m.line + 1 : 1, m.column >= 0 ? m.column + 1 : 1};
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    const SourceLocation at = location(node);
    throw SceneError(source_, at.line, at.column, message);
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

  // A name or keyword with its place.
  SourceText name(const YAML::Node& node, const std::string& what) const {
    return {text(node, what), location(node), node.Tag() == "!"};
  }

  // A number or expression (compiled by the builder).
  SourceText scalar(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a number or an expression");
    return {node.Scalar(), location(node), node.Tag() == "!"};
  }

  std::optional<SourceText> optionalScalar(const YAML::Node& node, const std::string& what) const {
    if (!node) return std::nullopt;
    return scalar(node, what);
  }

  std::optional<SourceText> optionalName(const YAML::Node& node, const std::string& what) const {
    if (!node) return std::nullopt;
    return name(node, what);
  }

  // A label in the markup of render/text/label_markup.hpp (its groups and quotes closed).
  std::optional<SourceText> optionalLabel(const YAML::Node& node, const std::string& what) const {
    std::optional<SourceText> l = optionalName(node, what);
    if (l) checkLabelSyntax(source_, l->text, l->at, l->quoted, what);
    return l;
  }

  SourceVector vec3(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence() || (node.size() != 3 && node.size() != 2))
      fail(node, what + " must be a list of 3 numbers [x, y, z] (or 2 for [x, y])");
    SourceVector v;
    v.at = location(node);
    for (std::size_t i = 0; i < node.size(); ++i)
      v.components.push_back(scalar(node[i], what + " component " + std::to_string(i + 1)));
    return v;
  }

  std::optional<SourceVector> optionalVec3(const YAML::Node& node, const std::string& what) const {
    if (!node) return std::nullopt;
    return vec3(node, what);
  }

  Axis axis(const YAML::Node& node, const std::string& what) const {
    const std::string a = text(node, what);
    if (a == "x" || a == "X") return Axis::X;
    if (a == "y" || a == "Y") return Axis::Y;
    if (a == "z" || a == "Z") return Axis::Z;
    fail(node, what + " must be x, y or z (got '" + a + "')");
  }

  AxisDescription axisOrVector(const YAML::Node& node, const std::string& what) const {
    AxisDescription a;
    a.at = location(node);
    if (node.IsScalar()) {
      a.named = axis(node, what);
    } else {
      a.vector = vec3(node, what);
    }
    return a;
  }

  std::optional<AxisDescription> optionalAxis(const YAML::Node& node,
                                              const std::string& what) const {
    if (!node) return std::nullopt;
    return axisOrVector(node, what);
  }

  bool boolean(const YAML::Node& node, const std::string& what) const {
    const std::string s = text(node, what);
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
    fail(node, what + " must be true or false (got '" + s + "')");
  }

  std::optional<bool> optionalBoolean(const YAML::Node& node, const std::string& what) const {
    if (!node) return std::nullopt;
    return boolean(node, what);
  }

  NameList nameList(const YAML::Node& node, const std::string& what, const char* kind) const {
    NameList out;
    if (node.IsScalar() && node.Scalar() == "all") {
      out.all = true;
      return out;
    }
    if (!node.IsSequence())
      fail(node, what + " must be a list of " + std::string(kind) + " names (or 'all')");
    for (const auto& n : node) out.names.push_back(name(n, what));
    return out;
  }

  std::optional<NameList> optionalFrames(const YAML::Node& node, const std::string& what) const {
    if (!node) return std::nullopt;
    return nameList(node, what, "frame");
  }

  std::optional<NameList> optionalPoints(const YAML::Node& node, const std::string& what) const {
    if (!node) return std::nullopt;
    return nameList(node, what, "point");
  }

  ColorDescription color(const YAML::Node& node, const std::string& what) const;
  RotationDescription rotation(const YAML::Node& node, const std::string& what) const;
  MotionDescription motion(const YAML::Node& node, const std::string& what) const;
  JointDescription joint(const YAML::Node& frame_node, const std::string& frame_name) const;

  void readParameters(const YAML::Node& node);
  void readTime(const YAML::Node& node);
  void readFrames(const YAML::Node& node);
  void readPoints(const YAML::Node& node);
  void readVectors(const YAML::Node& node);
  void readBodies(const YAML::Node& node);
  void readLoops(const YAML::Node& node);
  void readShow(const YAML::Node& node);
  void readCamera(const YAML::Node& node);

  std::string source_;
  SceneDescription scene_;
};

ColorDescription YamlReader::color(const YAML::Node& node, const std::string& what) const {
  const auto& named = colorNames();
  ColorDescription c;
  c.at = location(node);
  if (node.IsSequence()) {
    if (node.size() != 3 && node.size() != 4)
      fail(node, what + " must be [r, g, b] or [r, g, b, a] in 0..1, '#rrggbb' or a colour name");
    for (std::size_t i = 0; i < node.size(); ++i) c.components.push_back(scalar(node[i], what));
    return c;
  }
  const std::string s = text(node, what);
  if (const auto it = named.find(s); it != named.end()) {
    c.fixed = it->second;
    return c;
  }
  if (const auto hex = hexColor(s)) {
    c.fixed = *hex;
    return c;
  }
  std::vector<std::string> names;
  for (const auto& [k, v] : named) names.push_back(k);
  fail(node, what + " '" + s + "' is not a colour" + didYouMean(s, names) +
                 "; expected '#rrggbb', [r, g, b] or a name (blue, red, green, ...)");
}

// rotation: {axis: z, angle: 30 deg} | {euler: zxz, angles: [a, b, c]}
RotationDescription YamlReader::rotation(const YAML::Node& node, const std::string& what) const {
  RotationDescription r;
  r.at = location(node);
  if (node.IsMap()) {
    if (node["axis"]) {
      checkKeys(node, {"axis", "angle"}, what);
      r.axis_angle = true;
      r.axis = axisOrVector(node["axis"], what + " axis");
      r.angle = scalar(require(node, "angle", what), what + " angle");
      return r;
    }
    checkKeys(node, {"euler", "angles"}, what);
    const YAML::Node seq = require(node, "euler", what);
    const auto s = EulerSequence::parse(text(seq, what + " euler"));
    if (!s)
      fail(seq, what + " euler sequence '" + seq.Scalar() +
                    "' is not valid; expected e.g. zxz, zyx, 'extrinsic xyz'");
    r.axis_angle = false;
    r.sequence = *s;
    r.angles = vec3(require(node, "angles", what), what + " angles");
    return r;
  }
  fail(node, what + " must be {axis: z, angle: 30 deg} or {euler: zyx, angles: [a, b, c]}");
}

// motion: number | "expression" | {keyframes: [[t, v], ...], interpolation: cubic}
//       | {follow: base.signal, scale: k, offset: c} | {solve: initial guess}
MotionDescription YamlReader::motion(const YAML::Node& node, const std::string& what) const {
  MotionDescription m;
  if (!node) return m;
  m.at = location(node);
  m.given = true;
  if (node.IsNull()) return m;  // no motion given (also a missing list entry): constant
  if (node.IsScalar()) {
    m.kind = MotionDescription::Kind::Expression;
    m.expression = scalar(node, what);
    return m;
  }
  if (!node.IsMap())
    fail(node,
         what + " must be an expression of t, {keyframes: ...}, {follow: ...} or {solve: ...}");
  if (node["keyframes"]) {
    checkKeys(node, {"keyframes", "interpolation"}, what);
    const YAML::Node keys = node["keyframes"];
    if (!keys.IsSequence() || keys.size() == 0)
      fail(keys, what + " keyframes must be a list of [time, value] pairs");
    for (const auto& k : keys) {
      if (!k.IsSequence() || k.size() != 2) fail(k, what + " keyframe must be [time, value]");
      m.keys.push_back(
          {scalar(k[0], what + " keyframe time"), scalar(k[1], what + " keyframe value")});
    }
    if (const YAML::Node i = node["interpolation"]) {
      const std::string s = text(i, what + " interpolation");
      if (s == "quintic") {
        m.interpolation = Interpolation::Quintic;
      } else if (s != "cubic") {
        fail(i, what + " interpolation must be cubic or quintic (got '" + s + "')");
      }
    }
    m.kind = MotionDescription::Kind::Keyframes;
    return m;
  }
  if (node["follow"]) {
    checkKeys(node, {"follow", "scale", "offset"}, what);
    m.kind = MotionDescription::Kind::Follow;
    m.scale = optionalScalar(node["scale"], what + " scale");
    m.offset = optionalScalar(node["offset"], what + " offset");
    m.follow = name(node["follow"], what + " follow");
    return m;
  }
  if (node["solve"]) {
    checkKeys(node, {"solve"}, what);
    m.kind = MotionDescription::Kind::Solve;
    m.expression = scalar(node["solve"], what + " initial guess");
    return m;
  }
  if (node["simulate"]) {
    checkKeys(node, {"simulate", "rate", "force"}, what);
    readSimulatedMotion(node, m, source_);
    return m;
  }
  fail(node, what + " mapping needs one of: keyframes, follow, solve, simulate");
}

JointDescription YamlReader::joint(const YAML::Node& fnode, const std::string& frame_name) const {
  JointDescription d;
  d.at = location(fnode);
  const YAML::Node j = fnode["joint"];
  if (!j) return d;
  d.at = location(j);
  if (j.IsScalar() && j.Scalar() == "fixed") return d;
  if (!j.IsMap()) fail(j, "joint of frame '" + frame_name + "' must be a mapping with a type");
  const std::string type = text(require(j, "type", "joint"), "joint type");
  static const JointType types[] = {
      JointType::Fixed,           JointType::Revolute,  JointType::Prismatic,
      JointType::Planar,          JointType::Spherical, JointType::Free,
      JointType::Rolling,         JointType::DiffDrive, JointType::Bicycle,
      JointType::RollingOnCircle, JointType::Ackermann};
  const auto found = std::find_if(std::begin(types), std::end(types),
                                  [&](JointType t) { return jointTypeName(t) == type; });
  if (found == std::end(types)) {
    std::vector<std::string> names;
    for (const JointType t : types) names.push_back(jointTypeName(t));
    fail(j["type"], "unknown joint type '" + type + "'" + didYouMean(type, names) +
                        "; expected one of: fixed, revolute, prismatic, planar, spherical, free, "
                        "rolling, rolling_on_circle, diff_drive, bicycle, ackermann");
  }
  d.type = *found;
  const std::string what = "joint of frame '" + frame_name + "'";

  const auto coordinateNames = [&](std::size_t n) {
    if (const YAML::Node cn = j["coordinates"]) {
      if (!cn.IsSequence() || cn.size() != n)
        fail(cn, what + " coordinates must be a list of " + std::to_string(n) + " names");
      std::vector<SourceText> names;
      for (std::size_t i = 0; i < n; ++i) names.push_back(name(cn[i], what + " coordinate name"));
      d.coordinates = names;
    }
  };
  const auto motionList = [&](const std::vector<std::string>& whats) {
    const std::size_t n = whats.size();
    d.motions.assign(n, MotionDescription{});
    const YAML::Node mo = j["motion"];
    if (!mo) return;
    if (!mo.IsSequence() || mo.size() != n)
      fail(mo, what + " motion must be a list of " + std::to_string(n) + " motions");
    for (std::size_t i = 0; i < n; ++i) d.motions[i] = motion(mo[i], whats[i]);
  };

  switch (d.type) {
    case JointType::Fixed:
      checkKeys(j, {"type"}, what);
      break;
    case JointType::Revolute:
    case JointType::Prismatic:
      checkKeys(j, {"type", "axis", "coordinate", "motion", kJointDynamicsKey}, what);
      readJointDamping(j, d, source_);
      d.axis = optionalAxis(j["axis"], what + " axis");
      d.coordinate = optionalName(j["coordinate"], what + " coordinate");
      d.motion = motion(j["motion"], what + " motion");
      break;
    case JointType::Planar:
      checkKeys(j, {"type", "coordinates", "motion"}, what);
      coordinateNames(3);
      motionList({what + " motion x", what + " motion y", what + " motion theta"});
      break;
    case JointType::Spherical:
    case JointType::Free: {
      checkKeys(j, {"type", "sequence", "coordinates", "motion", "intermediate_frames"}, what);
      if (const YAML::Node s = j["sequence"]) {
        const auto parsed = EulerSequence::parse(text(s, what + " sequence"));
        if (!parsed)
          fail(s, what + " sequence '" + s.Scalar() +
                      "' is not an Euler sequence; expected e.g. zxz, zyx, 'extrinsic xyz'");
        d.sequence = *parsed;
      }
      const std::size_t n = d.type == JointType::Free ? 6 : 3;
      coordinateNames(n);
      motionList(std::vector<std::string>(n, what + " motion"));
      if (j["intermediate_frames"])
        d.intermediate_frames = boolean(j["intermediate_frames"], what + " intermediate_frames");
      break;
    }
    case JointType::Rolling:
      checkKeys(j, {"type", "radius", "axis", "along", "coordinate", "motion"}, what);
      d.radius = scalar(require(j, "radius", what), what + " radius");
      d.axis = optionalAxis(j["axis"], what + " axis");
      d.along = optionalAxis(j["along"], what + " along");
      d.coordinate = optionalName(j["coordinate"], what + " coordinate");
      d.motion = motion(j["motion"], what + " motion");
      break;
    case JointType::RollingOnCircle:
      checkKeys(j, {"type", "radius", "circle_radius", "side", "coordinate", "motion"}, what);
      d.radius = scalar(require(j, "radius", what), what + " radius");
      d.circle_radius = scalar(require(j, "circle_radius", what), what + " circle_radius");
      if (const YAML::Node side = j["side"]) {
        const std::string s = text(side, what + " side");
        if (s != "outside" && s != "inside")
          fail(side, what + " side must be outside or inside (got '" + excerpt(s) + "')");
        d.side = s == "inside" ? RollingSide::Inside : RollingSide::Outside;
      }
      d.coordinate = optionalName(j["coordinate"], what + " coordinate");
      d.motion = motion(j["motion"], what + " motion");
      break;
    case JointType::DiffDrive:
      checkKeys(j, {"type", "wheel_radius", "track", "left", "right", "initial"}, what);
      d.track = scalar(require(j, "track", what), what + " track");
      d.input_a = scalar(require(j, "left", what), what + " left wheel speed");
      d.input_b = scalar(require(j, "right", what), what + " right wheel speed");
      d.wheel_radius = scalar(require(j, "wheel_radius", what), what + " wheel_radius");
      d.initial = optionalVec3(j["initial"], what + " initial [x, y, theta]");
      break;
    case JointType::Ackermann:
      checkKeys(j, {"type", "wheel_radius", "wheelbase", "track", "speed", "steering", "initial"},
                what);
      d.track = scalar(require(j, "track", what), what + " track");
      [[fallthrough]];
    case JointType::Bicycle:
      if (d.type == JointType::Bicycle)
        checkKeys(j, {"type", "wheel_radius", "wheelbase", "speed", "steering", "initial"}, what);
      d.wheelbase = scalar(require(j, "wheelbase", what), what + " wheelbase");
      d.input_a = scalar(require(j, "speed", what), what + " speed");
      d.input_b = scalar(require(j, "steering", what), what + " steering");
      d.wheel_radius = scalar(require(j, "wheel_radius", what), what + " wheel_radius");
      d.initial = optionalVec3(j["initial"], what + " initial [x, y, theta]");
      break;
    case JointType::Intermediate:
      break;
  }
  return d;
}

void YamlReader::readParameters(const YAML::Node& node) {
  if (!node) return;
  if (!node.IsMap()) fail(node, "parameters must be a mapping of names to numbers");
  for (const auto& kv : node) {
    const std::string name = keyName(kv.first, "parameters");
    if (name.size() > kMaxNameLength) text(kv.first, "parameter name");
    if (name == "t" || name == "pi" || name == "e" || name == "deg")
      fail(kv.first, "parameter name '" + name + "' is reserved (t, pi, e and deg are built in)");
    scene_.parameters.push_back({SourceText{name, location(kv.first), kv.first.Tag() == "!"},
                                 scalar(kv.second, "parameter '" + name + "'")});
  }
}

void YamlReader::readTime(const YAML::Node& node) {
  if (!node) return;
  checkKeys(node, {"start", "end", "fps", "figure", "step"}, "time");
  TimeDescription& t = scene_.time;
  t.present = true;
  t.at = location(node);
  t.start = optionalScalar(node["start"], "time start");
  t.end = optionalScalar(node["end"], "time end");
  t.fps = optionalScalar(node["fps"], "time fps");
  t.step = optionalScalar(node["step"], "time step");
  if (const YAML::Node f = node["figure"]) {
    if (f.IsSequence()) {
      for (const auto& e : f) t.figure.push_back(scalar(e, "figure time"));
    } else {
      t.figure.push_back(scalar(f, "figure time"));
    }
  }
}

void YamlReader::readFrames(const YAML::Node& node) {
  if (!node) return;
  if (!node.IsSequence()) fail(node, "frames must be a list of frames");
  for (const auto& f : node) {
    checkKeys(f, {"name", "label", "parent", "position", "rotation", "joint", kFrameDynamicsKey},
              "frame");
    scene_.frames.push_back({});
    FrameDescription& d = scene_.frames.back();
    d.at = location(f);
    d.name = name(require(f, "name", "frame"), "frame name");
  }
  std::size_t k = 0;
  for (const auto& f : node) {
    FrameDescription& d = scene_.frames[k++];
    const std::string& frame = d.name.text;
    d.parent = optionalName(f["parent"], "frame parent");
    d.label = optionalLabel(f["label"], "frame label");
    d.position = optionalVec3(f["position"], "frame '" + frame + "' position");
    if (f["rotation"]) d.rotation = rotation(f["rotation"], "frame '" + frame + "' rotation");
    d.joint = joint(f, frame);
    readFrameInertia(f, d, source_);
  }
}

void YamlReader::readPoints(const YAML::Node& node) {
  if (!node) return;
  if (!node.IsSequence()) fail(node, "points must be a list");
  for (const auto& p : node) {
    checkKeys(p, {"name", "label", "frame", "position"}, "point");
    PointDescription d;
    d.name = name(require(p, "name", "point"), "point name");
    d.label = optionalLabel(p["label"], "point label");
    d.frame = optionalName(p["frame"], "point frame");
    d.position = optionalVec3(p["position"], "point '" + d.name.text + "' position");
    scene_.points.push_back(d);
  }
}

void YamlReader::readVectors(const YAML::Node& node) {
  if (!node) return;
  if (!node.IsSequence()) fail(node, "vectors must be a list");
  for (const auto& v : node) {
    checkKeys(v, {"name", "label", "from", "to", "in"}, "vector");
    VectorDescription d;
    d.from = name(require(v, "from", "vector"), "vector start");
    d.to = name(require(v, "to", "vector"), "vector end");
    d.name = optionalName(v["name"], "vector name");
    d.label = optionalLabel(v["label"], "vector label");
    d.in = optionalName(v["in"], "vector frame");
    scene_.vectors.push_back(d);
  }
}

void YamlReader::readBodies(const YAML::Node& node) {
  if (!node) return;
  if (!node.IsSequence()) fail(node, "bodies must be a list");
  static const BodyShape shapes[] = {BodyShape::Box,     BodyShape::Cylinder, BodyShape::Sphere,
                                     BodyShape::Capsule, BodyShape::Cone,     BodyShape::Link};
  for (const auto& b : node) {
    checkKeys(
        b,
        {"name", "frame", "shape", "size", "radius", "length", "height", "from", "to", "width",
         "position", "rotation", "color", kBodyDynamicsKeys[0], kBodyDynamicsKeys[1]},
        "body");
    BodyDescription d;
    d.at = location(b);
    d.frame = name(require(b, "frame", "body"), "body frame");
    d.name = optionalName(b["name"], "body name");
    if (b["shape"]) {
      const std::string shape = text(b["shape"], "body shape");
      const auto found = std::find_if(std::begin(shapes), std::end(shapes),
                                      [&](BodyShape v) { return bodyShapeName(v) == shape; });
      if (found == std::end(shapes)) {
        std::vector<std::string> names;
        for (const BodyShape v : shapes) names.push_back(bodyShapeName(v));
        fail(b["shape"], "unknown body shape '" + shape + "'" + didYouMean(shape, names) +
                             "; expected box, cylinder, sphere, capsule, cone or link");
      }
      d.shape = *found;
    }
    const std::string what = "body '" + (d.name ? d.name->text : d.frame.text) + "'";
    if (d.shape == BodyShape::Link) {
      d.from = optionalVec3(b["from"], what + " from");
      d.to = vec3(require(b, "to", what), what + " to");
      d.width = optionalScalar(b["width"], what + " width");
    } else if (d.shape == BodyShape::Box) {
      d.size = optionalVec3(b["size"], what + " size");
    } else {
      d.radius = scalar(require(b, "radius", what), what + " radius");
      if (d.shape != BodyShape::Sphere) {
        const YAML::Node l = b["length"] ? b["length"] : b["height"];
        if (!l) fail(b, what + " needs the key 'length'");
        d.length = scalar(l, what + " length");
      }
    }
    d.position = optionalVec3(b["position"], what + " position");
    if (b["rotation"]) d.rotation = rotation(b["rotation"], what + " rotation");
    if (b["color"]) d.color = color(b["color"], what + " color");
    readBodyMass(b, d, source_);
    scene_.bodies.push_back(d);
  }
}

void YamlReader::readLoops(const YAML::Node& node) {
  if (!node) return;
  scene_.has_loops = true;
  scene_.loops_at = location(node);
  if (!node.IsSequence()) fail(node, "loops must be a list");
  for (const auto& l : node) {
    checkKeys(l, {"name", "a", "b", "components"}, "loop");
    LoopDescription d;
    d.name =
        l["name"] ? text(l["name"], "loop name") : "loop" + std::to_string(scene_.loops.size() + 1);
    const auto end = [&](const char* key, SourceText& frame, std::optional<SourceVector>& p) {
      const YAML::Node e = require(l, key, "loop '" + d.name + "'");
      checkKeys(e, {"frame", "position"}, "loop end");
      frame = name(require(e, "frame", "loop end"), "loop end frame");
      p = optionalVec3(e["position"], "loop end position");
    };
    end("a", d.frame_a, d.a);
    end("b", d.frame_b, d.b);
    if (const YAML::Node c = l["components"]) {
      if (!c.IsSequence() || c.size() == 0) fail(c, "loop components must be a list of x, y, z");
      d.components.emplace();
      for (const auto& k : c) d.components->push_back(axis(k, "loop component"));
    }
    scene_.loops.push_back(d);
  }
}

void YamlReader::readShow(const YAML::Node& node) {
  if (!node) return;
  ShowDescription& s = scene_.show;
  s.present = true;
  std::vector<std::string> keys{
      "frames",          "frame_size",       "labels",       "vectors", "points", "velocity",
      "acceleration",    "angular_velocity", "velocity_sum", "traces",  "icr",    "centrodes",
      "instant_centres", "screw_axis",       "grid",         "scale",   "planar"};
  keys.insert(keys.end(), std::begin(kShowDynamicsKeys), std::end(kShowDynamicsKeys));
  checkKeys(node, keys, "show");
  readShowDynamics(node, s, source_);
  s.frames = optionalFrames(node["frames"], "show frames");
  s.frame_size = optionalScalar(node["frame_size"], "show frame_size");
  s.labels = optionalBoolean(node["labels"], "show labels");
  s.vectors = optionalBoolean(node["vectors"], "show vectors");
  s.points = optionalPoints(node["points"], "show points");
  s.velocity = optionalPoints(node["velocity"], "show velocity");
  s.acceleration = optionalPoints(node["acceleration"], "show acceleration");
  s.angular_velocity = optionalFrames(node["angular_velocity"], "show angular_velocity");
  if (const YAML::Node vs = node["velocity_sum"]) {
    if (!vs.IsSequence()) fail(vs, "show velocity_sum must be a list of {point, base, frame}");
    s.velocity_sum.emplace();
    for (const auto& e : vs) {
      checkKeys(e, {"point", "base", "frame"}, "velocity_sum");
      s.velocity_sum->push_back({name(require(e, "point", "velocity_sum"), "velocity_sum point"),
                                 name(require(e, "base", "velocity_sum"), "velocity_sum base"),
                                 name(require(e, "frame", "velocity_sum"), "velocity_sum frame")});
    }
  }
  s.traces = optionalPoints(node["traces"], "show traces");
  s.icr = optionalFrames(node["icr"], "show icr");
  if (const YAML::Node c = node["centrodes"]) {
    if (!c.IsSequence()) fail(c, "show centrodes must be a list of frames or {frame, relative_to}");
    s.centrodes.emplace();
    for (const auto& e : c) {
      if (e.IsScalar()) {
        s.centrodes->push_back({name(e, "centrode frame"), std::nullopt});
      } else {
        checkKeys(e, {"frame", "relative_to"}, "centrode");
        s.centrodes->push_back({name(require(e, "frame", "centrode"), "centrode frame"),
                                optionalName(e["relative_to"], "centrode relative_to")});
      }
    }
  }
  s.instant_centres = optionalFrames(node["instant_centres"], "show instant_centres");
  s.screw_axis = optionalFrames(node["screw_axis"], "show screw_axis");
  s.grid = optionalBoolean(node["grid"], "show grid");
  s.planar = optionalBoolean(node["planar"], "show planar");
  if (const YAML::Node sc = node["scale"]) {
    checkKeys(sc, {"velocity", "acceleration", "angular_velocity", "units"}, "show scale");
    if (const YAML::Node u = sc["units"]) {
      const std::string units = text(u, "show scale units");
      if (units != "world" && units != "pixels")
        fail(u, "show scale units must be world or pixels (got '" + units + "')");
      s.scale_in_pixels = units == "pixels";
    }
    s.velocity_scale = optionalScalar(sc["velocity"], "velocity scale");
    s.acceleration_scale = optionalScalar(sc["acceleration"], "acceleration scale");
    s.angular_velocity_scale = optionalScalar(sc["angular_velocity"], "angular_velocity scale");
  }
}

void YamlReader::readCamera(const YAML::Node& node) {
  if (!node) return;
  CameraDescription& c = scene_.camera;
  checkKeys(node,
            {"projection", "eye", "target", "up", "half_height", "fov", "azimuth", "elevation",
             "margin", "focus"},
            "camera");
  if (const YAML::Node p = node["projection"]) {
    const std::string s = text(p, "camera projection");
    if (s != "orthographic" && s != "perspective")
      fail(p, "camera projection must be orthographic or perspective (got '" + s + "')");
    c.orthographic = s == "orthographic";
  }
  c.eye = optionalVec3(node["eye"], "camera eye");
  c.target = optionalVec3(node["target"], "camera target");
  c.up = optionalVec3(node["up"], "camera up");
  c.half_height = optionalScalar(node["half_height"], "camera half_height");
  c.fov = optionalScalar(node["fov"], "camera fov (degrees)");
  c.azimuth = optionalScalar(node["azimuth"], "camera azimuth (degrees)");
  c.elevation = optionalScalar(node["elevation"], "camera elevation (degrees)");
  c.margin = optionalScalar(node["margin"], "camera margin");
  if (const YAML::Node f = node["focus"]) c.focus = name(f, "camera focus");
}

SceneDescription YamlReader::read(const YAML::Node& root) {
  if (!root.IsMap()) fail(root, "a scene file must be a mapping with frames, points, bodies, ...");
  checkKeys(root,
            {"name", "title", "description", "parameters", "time", "frames", "points", "vectors",
             "bodies", "loops", "show", "camera", kSceneDynamicsKey, kSimulationKey,
             kAnnotationsKey, kPanelsKey, kStylesKey, kQuadrotorsKey},
            "the scene");
  scene_.source = source_;
  if (root["name"]) scene_.name = text(root["name"], "name");
  if (root["title"]) scene_.title = text(root["title"], "title", kMaxTextLength);
  if (root["description"])
    scene_.description = text(root["description"], "description", kMaxTextLength);
  readParameters(root["parameters"]);
  readTime(root["time"]);
  readFrames(root["frames"]);
  readPoints(root["points"]);
  readVectors(root["vectors"]);
  readBodies(root["bodies"]);
  readLoops(root["loops"]);
  readShow(root["show"]);
  readCamera(root["camera"]);
  readGravity(root, scene_, source_);
  readSimulation(root, scene_, source_);
  readQuadrotors(root, scene_, source_);
  readAnnotations(root, scene_.annotations, source_);
  readScenePanels(root, scene_, source_);
  readStyles(root, scene_.styles, source_);
  return scene_;
}

}  // namespace

SceneDescription readSceneYaml(const std::string& yaml, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::DeepRecursion& e) {  // parse_scene's own limit normally comes first
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1,
                     "lists and mappings nested too deeply (see docs/limits.md)");
  } catch (const YAML::ParserException& e) {
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
  }
  try {
    return YamlReader(source).read(root);
  } catch (const YAML::BadConversion& e) {
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1,
                     "a value of the wrong kind here (a list or mapping where a single value was "
                     "expected, or the other way round)");
  } catch (const YAML::Exception& e) {
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
}

}  // namespace kinviz
