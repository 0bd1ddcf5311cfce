#include "kinematics/scene/scene_annotations.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/figure/label_syntax.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

// ---------------------------------------------------------------------------------------------
// Reading
// ---------------------------------------------------------------------------------------------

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
  explicit AnnotationReader(const YamlReader& r) : r_(r) {}

  AnnotationDescription read(const YAML::Node& node) const;

 private:
  AnnotationScalar scalar(const YAML::Node& node, const std::string& what,
                          std::size_t max_length = kMaxNameLength) const {
    const SourceText s =
        r_.boundedScalar(node, what, " must be a single value, not a list or mapping", max_length);
    return {s.text, s.at, s.quoted};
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
        r_.fail(node, what + " must be a name or a list of 2 or 3 values");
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
    r_.fail(n, what + " " + key + " must be true or false (got '" + excerpt(s) + "')");
  }

  // The node is a mapping (read() checks it first).
  void checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
                 const std::string& what) const {
    r_.checkKeys(map, allowed, what, KeyNameMessage::MustBeName);
  }

  const YamlReader& r_;
};

AnnotationDescription AnnotationReader::read(const YAML::Node& node) const {
  if (!node.IsMap())
    r_.fail(node,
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
    r_.fail(node, "an annotation needs the key 'type' (one of: " + list + ")");
  }
  const std::string type = scalar(type_node, "annotation type").text;
  const auto found =
      std::find_if(types.begin(), types.end(), [&](const auto& e) { return type == e.first; });
  if (found == types.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    r_.fail(type_node, "unknown annotation type '" + excerpt(type) + "'" + didYouMean(type, names) +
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
    checkLabelSyntax(r_.source(), d.label->text, d.label->at, d.label->quoted,
                     what + (node["text"] ? " text" : " label"));
  return d;
}

}  // namespace

void readAnnotations(const YAML::Node& root, std::vector<AnnotationDescription>& out,
                     const YamlReader& r) {
  const YAML::Node node = root[kAnnotationsKey];
  if (!node) return;
  if (!node.IsSequence()) r.fail(node, "annotations must be a list of {type: ..., ...} mappings");
  const AnnotationReader reader(r);
  for (const auto& a : node) out.push_back(reader.read(a));
}

// ---------------------------------------------------------------------------------------------
// Building
// ---------------------------------------------------------------------------------------------

namespace {

class AnnotationBuilder {
 public:
  AnnotationBuilder(const std::string& source, const Scene& scene, const NumberCompiler& number)
      : source_(source), m_(scene.model), number_(number) {}

  Annotation build(const AnnotationDescription& d) const;

 private:
  [[noreturn]] void fail(const SourceLocation& at, const std::string& message) const {
    throw SceneError(source_, at.line, at.column, message);
  }

  double number(const AnnotationScalar& s, const std::string& what) const {
    return number_(SourceText{s.text, s.at, s.quoted}, what);
  }

  double positive(const AnnotationScalar& s, const std::string& what) const {
    const double v = number(s, what);
    if (!(v > 0.0)) fail(s.at, what + " must be greater than 0");
    return v;
  }

  const AnnotationScalar& single(const AnnotationRef& r, const std::string& what,
                                 const char* expected) const {
    if (r.list) fail(r.at, what + " must be " + expected + ", not a list");
    return r.items[0];
  }

  std::vector<std::string> pointNames() const {
    std::vector<std::string> names;
    for (const auto& p : m_.points) names.push_back(p.name);
    return names;
  }
  std::vector<std::string> frameNames() const {
    std::vector<std::string> names;
    for (const auto& f : m_.frames) names.push_back(f.name);
    return names;
  }

  int point(const AnnotationScalar& s, const std::string& what) const {
    const int i = m_.pointIndex(s.text);
    if (i < 0)
      fail(s.at,
           what + " '" + excerpt(s.text) + "' is not a point" + didYouMean(s.text, pointNames()));
    return i;
  }

  int frame(const AnnotationScalar& s, const std::string& what) const {
    const int i = m_.frameIndex(s.text);
    if (i < 0)
      fail(s.at,
           what + " '" + excerpt(s.text) + "' is not a frame" + didYouMean(s.text, frameNames()));
    return i;
  }

  AnnotationPlace place(const AnnotationRef& r, const std::string& what) const;
  AnnotationDirection direction(const AnnotationRef& r, const std::string& what) const;
  void jointAngle(const AnnotationDescription& d, Annotation& a, const std::string& what) const;
  void slider(const AnnotationDescription& d, Annotation& a, const std::string& what) const;

  const std::string& source_;
  const Model& m_;
  const NumberCompiler& number_;
};

AnnotationPlace AnnotationBuilder::place(const AnnotationRef& r, const std::string& what) const {
  AnnotationPlace p;
  if (r.list) {
    p.kind = AnnotationPlace::Kind::Fixed;
    for (std::size_t i = 0; i < r.items.size(); ++i)
      p.position(Eigen::Index(i)) =
          number(r.items[i], what + " component " + std::to_string(i + 1));
    return p;
  }
  const AnnotationScalar& s = r.items[0];
  if (const int i = m_.pointIndex(s.text); i >= 0) {
    p.kind = AnnotationPlace::Kind::Point;
    p.index = i;
    return p;
  }
  if (const int i = m_.frameIndex(s.text); i >= 0) {
    p.kind = AnnotationPlace::Kind::Frame;
    p.index = i;
    return p;
  }
  std::vector<std::string> names = pointNames();
  for (const auto& f : frameNames()) names.push_back(f);
  fail(s.at, what + " '" + excerpt(s.text) + "' is neither a point nor a frame" +
                 didYouMean(s.text, names) +
                 "; expected a point, a frame (its origin) or [x, y, z] in I");
}

AnnotationDirection AnnotationBuilder::direction(const AnnotationRef& r,
                                                 const std::string& what) const {
  AnnotationDirection d;
  if (r.list) {
    if (r.items.size() != 2)
      fail(r.at, what +
                     " must be a line [P, Q] of two points, a frame axis such as F1.x, a "
                     "vector's name, v(P) or a(P)");
    d.kind = AnnotationDirection::Kind::Line;
    d.from = point(r.items[0], what + " line start");
    d.to = point(r.items[1], what + " line end");
    if (d.from == d.to) fail(r.at, what + " line [P, Q] needs two different points");
    return d;
  }
  const AnnotationScalar& s = r.items[0];
  const std::string& t = s.text;
  // v(P), a(P): a point's velocity or acceleration.
  if (t.size() > 3 && (t[0] == 'v' || t[0] == 'a') && t[1] == '(' && t.back() == ')') {
    d.kind =
        t[0] == 'v' ? AnnotationDirection::Kind::Velocity : AnnotationDirection::Kind::Acceleration;
    AnnotationScalar inner = s;
    inner.text = t.substr(2, t.size() - 3);
    d.point = point(inner, what + (t[0] == 'v' ? " velocity of" : " acceleration of"));
    return d;
  }
  for (std::size_t i = 0; i < m_.vectors.size(); ++i) {
    if (!m_.vectors[i].name.empty() && m_.vectors[i].name == t) {
      d.kind = AnnotationDirection::Kind::Vector;
      d.vector = int(i);
      return d;
    }
  }
  // F.x, -F.y: a frame's axis.
  const std::size_t dot = t.rfind('.');
  if (dot != std::string::npos && dot + 2 == t.size()) {
    const bool minus = !t.empty() && t[0] == '-';
    const std::string name = t.substr(minus ? 1 : 0, dot - (minus ? 1 : 0));
    const char axis = char(std::tolower(static_cast<unsigned char>(t[dot + 1])));
    AnnotationScalar frame_text = s;
    frame_text.text = name;
    d.kind = AnnotationDirection::Kind::FrameAxis;
    d.frame = frame(frame_text, what + " frame");
    if (axis != 'x' && axis != 'y' && axis != 'z')
      fail(s.at, what + " '" + excerpt(t) + "': the axis after '.' must be x, y or z");
    d.axis = axis - 'x';
    d.sign = minus ? -1.0 : 1.0;
    return d;
  }
  std::vector<std::string> candidates;
  for (const auto& f : m_.frames) candidates.push_back(f.name + ".x");
  for (const auto& v : m_.vectors)
    if (!v.name.empty()) candidates.push_back(v.name);
  fail(s.at, what + " '" + excerpt(t) + "' is not a direction" + didYouMean(t, candidates) +
                 "; expected a frame axis such as F1.x or -I.y, a vector's name, v(P), a(P) or "
                 "a line [P, Q]");
}

// "theta2" -> "theta_2": a coordinate's name as a label, trailing digits as a subscript.
std::string coordinateLabel(const std::string& name) {
  std::size_t k = name.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
  if (k == 0 || k == name.size() || name.find('_') != std::string::npos) return name;
  return name.substr(0, k) + "_" + name.substr(k);
}

void AnnotationBuilder::jointAngle(const AnnotationDescription& d, Annotation& a,
                                   const std::string& what) const {
  const AnnotationScalar& s = single(*d.coordinate, what + " coordinate", "a coordinate's name");
  const int c = m_.coordinateIndex(s.text);
  if (c < 0) {
    std::vector<std::string> names;
    for (const auto& k : m_.coordinates) names.push_back(k.name);
    fail(s.at, what + " coordinate '" + excerpt(s.text) + "' is not a coordinate" +
                   didYouMean(s.text, names));
  }
  for (const char* key : {"from", "to", "at"}) {
    const auto& r = std::string(key) == "from" ? d.from : std::string(key) == "to" ? d.to : d.place;
    if (r)
      fail(r->at, what + " for coordinate '" + s.text + "' takes no '" + key +
                      "' (the arc runs from the parent's axis to the child's at the joint)");
  }
  for (std::size_t n = 0; n < m_.nodes.size(); ++n) {
    if (m_.nodes[n].coordinate != c) continue;
    if (m_.nodes[n].joint != AxisJoint::Revolute)
      fail(s.at, what + " coordinate '" + s.text +
                     "' moves a prismatic joint; an angle arc needs a revolute coordinate");
    a.node = int(n);
  }
  if (a.node < 0)
    fail(s.at, what + " coordinate '" + s.text +
                   "' turns no joint of its own (it is computed from others); expected the "
                   "coordinate of a revolute joint");
  a.type = AnnotationType::JointAngle;
  a.coordinate = c;
  if (!a.has_label) {
    a.label = coordinateLabel(s.text);
    a.has_label = true;
  }
}

void AnnotationBuilder::slider(const AnnotationDescription& d, Annotation& a,
                               const std::string& what) const {
  if (!d.frame) fail(d.at, what + " needs the key 'frame' (the frame on the prismatic joint)");
  const AnnotationScalar& s = single(*d.frame, what + " frame", "a frame's name");
  a.frame = frame(s, what + " frame");
  const int node = m_.frames[std::size_t(a.frame)].node;
  if (node < 0 || m_.nodes[std::size_t(node)].joint != AxisJoint::Prismatic)
    fail(s.at, what + " frame '" + s.text +
                   "' does not slide on a prismatic joint; expected the frame of a prismatic "
                   "joint");
  a.node = node;
  a.coordinate = m_.nodes[std::size_t(node)].coordinate;
  if (d.hatched) a.hatched = *d.hatched;
}

Annotation AnnotationBuilder::build(const AnnotationDescription& d) const {
  Annotation a;
  a.type = d.type;
  a.where = d.at;
  const std::string what = std::string(annotationTypeName(d.type)) + " annotation";
  if (d.label) {
    a.label = d.label->text;
    a.has_label = true;
  }
  const auto need = [&](const std::optional<AnnotationRef>& r, const char* key) {
    if (!r) fail(d.at, what + " needs the key '" + key + "'");
    return *r;
  };
  if (d.size) {
    if (d.type == AnnotationType::Dimension) {
      a.size = number(*d.size, what + " offset");
      if (a.size == 0.0) fail(d.size->at, what + " offset must not be 0");
    } else {
      const char* key = d.type == AnnotationType::Angle         ? " radius"
                        : d.type == AnnotationType::SliderGuide ? " width"
                                                                : " size";
      a.size = positive(*d.size, what + key);
    }
  }
  switch (d.type) {
    case AnnotationType::Angle:
    case AnnotationType::JointAngle:
    case AnnotationType::RightAngle:
      if (d.type != AnnotationType::RightAngle && d.coordinate) {
        jointAngle(d, a, what);
        a.arrow = true;
        a.reference = d.reference.value_or(true);
        break;
      }
      a.from_dir = direction(need(d.from, "from"), what + " from");
      a.to_dir = direction(need(d.to, "to"), what + " to");
      if (d.place) {
        a.at = place(*d.place, what + " at");
        a.has_at = true;
      }
      a.arrow = d.arrow.value_or(false);
      a.reference = d.reference.value_or(false);
      break;
    case AnnotationType::Text:
      if (!d.label) fail(d.at, what + " needs the key 'text'");
      if (d.place && d.image)
        fail(d.image->at,
             what + " is either at a place ('at') or on the image ('image'), not both");
      if (d.place) {
        a.at = place(*d.place, what + " at");
        a.has_at = true;
      } else if (d.image) {
        if (d.image->list) {
          if (d.image->items.size() != 2)
            fail(d.image->at, what + " image must be [x, y] (fractions of width and height)");
          Eigen::Vector2d f;
          for (int i = 0; i < 2; ++i) {
            f(i) = number(d.image->items[std::size_t(i)], what + " image position");
            if (f(i) < 0.0 || f(i) > 1.0)
              fail(d.image->items[std::size_t(i)].at,
                   what +
                       " image position must be between 0 and 1 (a fraction of the width "
                       "and height from the top-left corner)");
          }
          a.image = f;
        } else {
          static const std::vector<std::string> corners = {"top_left", "top_right", "bottom_left",
                                                           "bottom_right"};
          const AnnotationScalar& s = d.image->items[0];
          const auto it = std::find(corners.begin(), corners.end(), s.text);
          if (it == corners.end())
            fail(s.at, what + " image '" + excerpt(s.text) + "' is not a corner" +
                           didYouMean(s.text, corners) +
                           "; expected top_left, top_right, bottom_left, bottom_right or [x, y]");
          a.corner = ImageCorner(int(it - corners.begin()) + 1);
        }
      } else {
        fail(d.at, what +
                       " needs 'at' (a point, a frame or [x, y, z]) or 'image' (a corner or "
                       "[x, y] fractions)");
      }
      if (d.offset) {
        if (!d.offset->list || d.offset->items.size() != 2)
          fail(d.offset->at, what + " offset must be [x, y] in pixels (x right, y down)");
        for (int i = 0; i < 2; ++i)
          a.offset_px(i) = number(d.offset->items[std::size_t(i)], what + " offset");
      }
      break;
    case AnnotationType::Title:
    case AnnotationType::Caption:
      if (!d.label) fail(d.at, what + " needs the key 'text'");
      break;
    case AnnotationType::Dimension:
      a.from = place(need(d.from, "from"), what + " from");
      a.to = place(need(d.to, "to"), what + " to");
      a.value = d.value.value_or(!d.label);
      if (d.units) a.units = d.units->text;
      break;
    case AnnotationType::PointLabel:
      a.point =
          point(single(need(d.point, "point"), what + " point", "a point's name"), what + " point");
      if (!a.has_label) {
        const Point& p = m_.points[std::size_t(a.point)];
        a.label = p.label.empty() ? p.name : p.label;
        a.has_label = true;
      }
      break;
    case AnnotationType::Ground:
      a.from = place(need(d.from, "from"), what + " from");
      a.to = place(need(d.to, "to"), what + " to");
      if (d.side) {
        if (d.side->text != "left" && d.side->text != "right")
          fail(d.side->at, what +
                               " side must be left or right (of the line from 'from' to "
                               "'to', as drawn; got '" +
                               excerpt(d.side->text) + "')");
        a.hatch_left = d.side->text == "left";
      }
      break;
    case AnnotationType::Pin:
      a.at = place(need(d.place, "at"), what + " at");
      a.has_at = true;
      if (d.towards) {
        static const std::vector<std::string> ways = {"down", "up", "left", "right"};
        const auto it = std::find(ways.begin(), ways.end(), d.towards->text);
        if (it == ways.end())
          fail(d.towards->at, what + " towards '" + excerpt(d.towards->text) + "' is not a side" +
                                  didYouMean(d.towards->text, ways) +
                                  "; expected down, up, left or right (where the ground is)");
        a.towards = Towards(int(it - ways.begin()));
      }
      break;
    case AnnotationType::SliderGuide:
      slider(d, a, what);
      break;
  }
  return a;
}

}  // namespace

std::vector<Annotation> buildAnnotationList(const std::vector<AnnotationDescription>& descriptions,
                                            const std::string& source, const Scene& scene,
                                            const NumberCompiler& number) {
  const AnnotationBuilder builder(source, scene, number);
  std::vector<Annotation> built;
  for (const AnnotationDescription& d : descriptions) built.push_back(builder.build(d));
  return built;
}

void buildAnnotations(const std::vector<AnnotationDescription>& descriptions,
                      const std::string& source, Scene& scene, const NumberCompiler& number) {
  scene.annotations = buildAnnotationList(descriptions, source, scene, number);
}

}  // namespace kinviz
