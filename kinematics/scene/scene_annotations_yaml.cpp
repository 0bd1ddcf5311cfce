#include "kinematics/scene/scene_annotations_yaml.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/figure/label_syntax.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_description.hpp"
#include "kinematics/scene/yaml_location.hpp"

namespace kinviz {

const char* annotationTypeName(AnnotationType type) {
  switch (type) {
    case AnnotationType::Angle:
    case AnnotationType::JointAngle:
      return "angle";
    case AnnotationType::RightAngle:
      return "right_angle";
    case AnnotationType::Text:
      return "text";
    case AnnotationType::Title:
      return "title";
    case AnnotationType::Caption:
      return "caption";
    case AnnotationType::Dimension:
      return "dimension";
    case AnnotationType::PointLabel:
      return "point_label";
    case AnnotationType::Ground:
      return "ground";
    case AnnotationType::Pin:
      return "pin";
    case AnnotationType::SliderGuide:
      return "slider_guide";
  }
  return "text";
}

namespace {

class AnnotationReader {
 public:
  explicit AnnotationReader(const std::string& source) : source_(source) {}

  AnnotationDescription read(const YAML::Node& node) const;

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    const SourceLocation at = yamlLocation(node);
    throw SceneError(source_, at.line, at.column, message);
  }

  AnnotationScalar scalar(const YAML::Node& node, const std::string& what,
                          std::size_t max_length = kMaxNameLength) const {
    if (!node.IsScalar()) fail(node, what + " must be a single value, not a list or mapping");
    if (node.Scalar().size() > max_length)
      fail(node, what + " is " + std::to_string(node.Scalar().size()) +
                     " bytes long, expected at most " + std::to_string(max_length) +
                     " (see docs/limits.md)");
    return {node.Scalar(), yamlLocation(node), node.Tag() == "!"};
  }

  std::optional<AnnotationScalar> optionalScalar(const YAML::Node& map, const char* key,
                                                 const std::string& what) const {
    const YAML::Node n = map[key];
    if (!n) return std::nullopt;
    return scalar(n, what + " " + key);
  }

  // A name or a list of names or numbers.
  AnnotationRef ref(const YAML::Node& node, const std::string& what) const {
    AnnotationRef r;
    r.at = yamlLocation(node);
    if (node.IsSequence()) {
      r.list = true;
      if (node.size() < 2 || node.size() > 3)
        fail(node, what + " must be a name or a list of 2 or 3 values");
      for (const auto& e : node) r.items.push_back(scalar(e, what + " entry"));
      return r;
    }
    r.items.push_back(scalar(node, what));
    return r;
  }

  std::optional<AnnotationRef> optionalRef(const YAML::Node& map, const char* key,
                                           const std::string& what) const {
    const YAML::Node n = map[key];
    if (!n) return std::nullopt;
    return ref(n, what + " " + key);
  }

  std::optional<bool> optionalBool(const YAML::Node& map, const char* key,
                                   const std::string& what) const {
    const YAML::Node n = map[key];
    if (!n) return std::nullopt;
    const std::string s = scalar(n, what + " " + key).text;
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
    fail(n, what + " " + key + " must be true or false (got '" + excerpt(s) + "')");
  }

  void checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
                 const std::string& what) const {
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, "a key in " + what + " must be a name");
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, "unknown key '" + excerpt(key) + "' in " + what + didYouMean(key, allowed) +
                           "; expected one of: " + list);
      }
    }
  }

  const std::string& source_;
};

AnnotationDescription AnnotationReader::read(const YAML::Node& node) const {
  if (!node.IsMap())
    fail(node,
         "an annotation must be a mapping with a type, e.g. {type: angle, from: I.x, to: F1.x}");
  static const std::array<std::pair<const char*, AnnotationType>, 10> types = {{
      {"angle", AnnotationType::Angle},
      {"right_angle", AnnotationType::RightAngle},
      {"text", AnnotationType::Text},
      {"title", AnnotationType::Title},
      {"caption", AnnotationType::Caption},
      {"dimension", AnnotationType::Dimension},
      {"point_label", AnnotationType::PointLabel},
      {"ground", AnnotationType::Ground},
      {"pin", AnnotationType::Pin},
      {"slider_guide", AnnotationType::SliderGuide},
  }};
  std::vector<std::string> names;
  for (const auto& [n, t] : types) names.push_back(n);
  const YAML::Node type_node = node["type"];
  if (!type_node) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    fail(node, "an annotation needs the key 'type' (one of: " + list + ")");
  }
  const std::string type = scalar(type_node, "annotation type").text;
  const auto found =
      std::find_if(types.begin(), types.end(), [&](const auto& e) { return type == e.first; });
  if (found == types.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    fail(type_node, "unknown annotation type '" + excerpt(type) + "'" + didYouMean(type, names) +
                        "; expected one of: " + list);
  }
  AnnotationDescription d;
  d.type = found->second;
  d.at = yamlLocation(node);
  const std::string what = std::string(found->first) + " annotation";
  switch (d.type) {
    case AnnotationType::Angle:
    case AnnotationType::JointAngle:
      checkKeys(node,
                {"type", "from", "to", "at", "coordinate", "radius", "label", "arrow", "reference"},
                what);
      d.coordinate = optionalRef(node, "coordinate", what);
      d.size = optionalScalar(node, "radius", what);
      d.arrow = optionalBool(node, "arrow", what);
      d.reference = optionalBool(node, "reference", what);
      break;
    case AnnotationType::RightAngle:
      checkKeys(node, {"type", "from", "to", "at", "size"}, what);
      d.size = optionalScalar(node, "size", what);
      break;
    case AnnotationType::Text:
      checkKeys(node, {"type", "text", "at", "image", "offset"}, what);
      d.image = optionalRef(node, "image", what);
      d.offset = optionalRef(node, "offset", what);
      break;
    case AnnotationType::Title:
    case AnnotationType::Caption:
      checkKeys(node, {"type", "text"}, what);
      break;
    case AnnotationType::Dimension:
      checkKeys(node, {"type", "from", "to", "label", "value", "offset", "units"}, what);
      d.value = optionalBool(node, "value", what);
      d.size = optionalScalar(node, "offset", what);
      d.units = optionalScalar(node, "units", what);
      break;
    case AnnotationType::PointLabel:
      checkKeys(node, {"type", "point", "label"}, what);
      d.point = optionalRef(node, "point", what);
      break;
    case AnnotationType::Ground:
      checkKeys(node, {"type", "from", "to", "side"}, what);
      d.side = optionalScalar(node, "side", what);
      break;
    case AnnotationType::Pin:
      checkKeys(node, {"type", "at", "size", "towards"}, what);
      d.size = optionalScalar(node, "size", what);
      d.towards = optionalScalar(node, "towards", what);
      break;
    case AnnotationType::SliderGuide:
      checkKeys(node, {"type", "frame", "width", "hatched"}, what);
      d.frame = optionalRef(node, "frame", what);
      d.size = optionalScalar(node, "width", what);
      d.hatched = optionalBool(node, "hatched", what);
      break;
  }
  d.from = optionalRef(node, "from", what);
  d.to = optionalRef(node, "to", what);
  d.place = optionalRef(node, "at", what);
  if (const YAML::Node l = node["label"]) d.label = scalar(l, what + " label");
  if (const YAML::Node t = node["text"]) d.label = scalar(t, what + " text", kMaxTextLength);
  if (d.label)
    checkLabelSyntax(source_, d.label->text, d.label->at, d.label->quoted,
                     what + (node["text"] ? " text" : " label"));
  return d;
}

}  // namespace

void readAnnotations(const YAML::Node& root, std::vector<AnnotationDescription>& out,
                     const std::string& source) {
  const YAML::Node node = root[kAnnotationsKey];
  if (!node) return;
  if (!node.IsSequence())
    throw SceneError(source, yamlLocation(node).line, yamlLocation(node).column,
                     "annotations must be a list of {type: ..., ...} mappings");
  const AnnotationReader reader(source);
  for (const auto& a : node) out.push_back(reader.read(a));
}

}  // namespace kinviz
