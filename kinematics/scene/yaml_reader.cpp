#include "kinematics/scene/yaml_reader.hpp"

#include <algorithm>
#include <utility>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/figure/color_names.hpp"
#include "kinematics/scene/figure/label_syntax.hpp"
#include "kinematics/scene/yaml_location.hpp"

namespace kinviz {

YamlReader::YamlReader(std::string source) : source_(std::move(source)) {}

void YamlReader::fail(const YAML::Node& node, const std::string& message) const {
  failAt(source_, node, message);
}

void YamlReader::fail(const SourceLocation& at, const std::string& message) const {
  failAt(source_, at, message);
}

void YamlReader::checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
                           const std::string& what, KeyNameMessage not_a_name) const {
  if (!map.IsMap()) fail(map, what + " must be a mapping of keys to values");
  for (const auto& kv : map) {
    if (not_a_name == KeyNameMessage::MustBeName && !kv.first.IsScalar())
      fail(kv.first, "a key in " + what + " must be a name");
    const std::string key = keyName(kv.first, what);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(kv.first, "unknown key '" + excerpt(key) + "' in " + what + didYouMean(key, allowed) +
                         "; expected one of: " + list);
    }
  }
}

std::string YamlReader::keyName(const YAML::Node& key, const std::string& what) const {
  if (!key.IsScalar())
    fail(key, std::string("a key in ") + what + " is a " +
                  (key.IsSequence() ? "list"
                   : key.IsMap()    ? "mapping"
                                    : "null") +
                  ", expected a name");
  return key.Scalar();
}

YAML::Node YamlReader::require(const YAML::Node& map, const char* key,
                               const std::string& what) const {
  const YAML::Node n = map[key];
  if (!n) fail(map, what + " needs the key '" + std::string(key) + "'");
  return n;
}

SourceText YamlReader::boundedScalar(const YAML::Node& node, const std::string& what,
                                     const std::string& not_scalar, std::size_t max_length) const {
  if (!node.IsScalar()) fail(node, what + not_scalar);
  if (node.Scalar().size() > max_length)
    fail(node, what + " is " + std::to_string(node.Scalar().size()) +
                   " bytes long, expected at most " + std::to_string(max_length) +
                   " (see docs/limits.md)");
  return {node.Scalar(), yamlLocation(node), node.Tag() == "!"};
}

std::string YamlReader::text(const YAML::Node& node, const std::string& what,
                             std::size_t max_length) const {
  return boundedScalar(node, what, " must be a text value", max_length).text;
}

SourceText YamlReader::name(const YAML::Node& node, const std::string& what) const {
  return {text(node, what), yamlLocation(node), node.Tag() == "!"};
}

SourceText YamlReader::scalar(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a number or an expression");
  return {node.Scalar(), yamlLocation(node), node.Tag() == "!"};
}

std::optional<SourceText> YamlReader::optionalScalar(const YAML::Node& node,
                                                     const std::string& what) const {
  if (!node) return std::nullopt;
  return scalar(node, what);
}

std::optional<SourceText> YamlReader::optionalName(const YAML::Node& node,
                                                   const std::string& what) const {
  if (!node) return std::nullopt;
  return name(node, what);
}

std::optional<SourceText> YamlReader::optionalLabel(const YAML::Node& node,
                                                    const std::string& what) const {
  std::optional<SourceText> l = optionalName(node, what);
  if (l) checkLabelSyntax(source_, l->text, l->at, l->quoted, what);
  return l;
}

SourceVector YamlReader::vec3(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence() || (node.size() != 3 && node.size() != 2))
    fail(node, what + " must be a list of 3 numbers [x, y, z] (or 2 for [x, y])");
  SourceVector v;
  v.at = yamlLocation(node);
  for (std::size_t i = 0; i < node.size(); ++i)
    v.components.push_back(scalar(node[i], what + " component " + std::to_string(i + 1)));
  return v;
}

std::optional<SourceVector> YamlReader::optionalVec3(const YAML::Node& node,
                                                     const std::string& what) const {
  if (!node) return std::nullopt;
  return vec3(node, what);
}

Axis YamlReader::axis(const YAML::Node& node, const std::string& what) const {
  const std::string a = text(node, what);
  if (a == "x" || a == "X") return Axis::X;
  if (a == "y" || a == "Y") return Axis::Y;
  if (a == "z" || a == "Z") return Axis::Z;
  fail(node, what + " must be x, y or z (got '" + a + "')");
}

AxisDescription YamlReader::axisOrVector(const YAML::Node& node, const std::string& what) const {
  AxisDescription a;
  a.at = yamlLocation(node);
  if (node.IsScalar()) {
    a.named = axis(node, what);
  } else {
    a.vector = vec3(node, what);
  }
  return a;
}

std::optional<AxisDescription> YamlReader::optionalAxis(const YAML::Node& node,
                                                        const std::string& what) const {
  if (!node) return std::nullopt;
  return axisOrVector(node, what);
}

// rotation: {axis: z, angle: 30 deg} | {euler: zxz, angles: [a, b, c]}
RotationDescription YamlReader::rotation(const YAML::Node& node, const std::string& what) const {
  RotationDescription r;
  r.at = yamlLocation(node);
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

bool YamlReader::boolean(const YAML::Node& node, const std::string& what) const {
  const std::string s = text(node, what);
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail(node, what + " must be true or false (got '" + s + "')");
}

std::optional<bool> YamlReader::optionalBoolean(const YAML::Node& node,
                                                const std::string& what) const {
  if (!node) return std::nullopt;
  return boolean(node, what);
}

NameList YamlReader::nameList(const YAML::Node& node, const std::string& what,
                              const char* kind) const {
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

std::array<float, 4> YamlReader::namedColor(const YAML::Node& node, const std::string& name,
                                            const std::string& what) const {
  const auto& named = colorNames();
  if (const auto it = named.find(name); it != named.end()) return it->second;
  if (const auto hex = hexColor(name)) return *hex;
  std::vector<std::string> names;
  for (const auto& [k, v] : named) names.push_back(k);
  fail(node, what + " '" + name + "' is not a colour" + didYouMean(name, names) +
                 "; expected '#rrggbb', [r, g, b] or a name (blue, red, green, ...)");
}

}  // namespace kinviz
