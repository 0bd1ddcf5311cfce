#include "kinematics/scene/scene_styles.hpp"

#include <cmath>
#include <cstdlib>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/figure/quantity_names.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

namespace {

// Longest dash list and widest line a style may ask for (docs/limits.md).
constexpr std::size_t kMaxDashEntries = 16;
constexpr float kMaxWidthPx = 100.0f;
constexpr float kMaxDashPx = 1000.0f;

class StyleReader {
 public:
  explicit StyleReader(const YamlReader& r) : r_(r) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    r_.fail(node, message);
  }

  void keys(const YAML::Node& node, const std::vector<std::string>& allowed,
            const std::string& what) const {
    if (!node.IsMap()) fail(node, what + " must be a mapping");
    for (const auto& kv : node) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
      bool ok = false;
      for (const std::string& a : allowed) ok |= a == k;
      if (!ok) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, what + ": unknown key '" + k + "'" + didYouMean(k, allowed) +
                           "; expected one of " + list);
      }
    }
  }

  // A plain number (no expression): styles are fixed for the whole scene.
  float number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a number");
    const std::string& s = node.Scalar();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
      fail(node, what + " must be a number (got '" + s + "')");
    return float(v);
  }

  std::array<float, 4> color(const YAML::Node& node, const std::string& what) const {
    if (node.IsSequence()) {
      if (node.size() != 3 && node.size() != 4)
        fail(node, what + " must be [r, g, b] or [r, g, b, a] in 0..1, '#rrggbb' or a colour name");
      std::array<float, 4> c{0, 0, 0, 1};
      for (std::size_t i = 0; i < node.size(); ++i) {
        c[i] = number(node[i], what);
        if (!(c[i] >= 0.0f && c[i] <= 1.0f))
          fail(node[i], what + " components must be in [0, 1] (got " + node[i].Scalar() + ")");
      }
      return c;
    }
    if (!node.IsScalar()) fail(node, what + " must be a colour name, '#rrggbb' or [r, g, b]");
    return r_.namedColor(node, node.Scalar(), what);
  }

  std::vector<float> dash(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence())
      fail(node, what + " must be a list of dash and gap lengths in pixels, e.g. [6, 4]");
    if (node.size() > kMaxDashEntries)
      fail(node, what + " has " + std::to_string(node.size()) + " entries, expected at most " +
                     std::to_string(kMaxDashEntries));
    if (node.size() % 2 != 0)
      fail(node, what + " must have an even number of entries (dash, gap, dash, gap, ...)");
    std::vector<float> out;
    for (const YAML::Node& n : node) {
      const float v = number(n, what);
      if (!(v > 0.0f && v <= kMaxDashPx))
        fail(n, what + " lengths must be positive pixels up to " + std::to_string(int(kMaxDashPx)) +
                    " (got " + n.Scalar() + ")");
      out.push_back(v);
    }
    return out;
  }

  float opacity(const YAML::Node& node, const std::string& what) const {
    const float v = number(node, what);
    if (!(v >= 0.0f && v <= 1.0f))
      fail(node, what + " must be in [0, 1] (got " + node.Scalar() + ")");
    return v;
  }

  float width(const YAML::Node& node, const std::string& what) const {
    const float v = number(node, what);
    if (!(v >= 0.0f && v <= kMaxWidthPx))
      fail(node, what + " must be a width in pixels in [0, " + std::to_string(int(kMaxWidthPx)) +
                     "] (got " + node.Scalar() + ")");
    return v;
  }

  bool boolean(const YAML::Node& node, const std::string& what) const {
    bool b = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, b))
      fail(node, what + " must be true or false");
    return b;
  }

  ElementStyle element(const YAML::Node& node, const std::string& kind,
                       const std::string& what) const {
    std::vector<std::string> allowed = {"color", "width", "dash", "opacity"};
    if (kind == "frames") allowed.insert(allowed.end(), {"triad", "ghost"});
    if (kind == "bodies") allowed.push_back("ghost");
    if (kind == "traces") allowed.push_back("tail");
    keys(node, allowed, what);
    ElementStyle s;
    if (node["color"]) s.color = color(node["color"], what + " color");
    if (node["width"]) s.width_px = width(node["width"], what + " width");
    if (node["dash"]) s.dash_px = dash(node["dash"], what + " dash");
    if (node["opacity"]) s.opacity = opacity(node["opacity"], what + " opacity");
    if (node["ghost"]) s.ghost = boolean(node["ghost"], what + " ghost");
    if (const YAML::Node t = node["tail"]) {
      const float v = number(t, what + " tail");
      if (!(v > 0.0f))
        fail(t, what + " tail must be a positive time in seconds (got " + t.Scalar() + ")");
      s.tail_s = v;
    }
    if (const YAML::Node t = node["triad"]) {
      const std::string v = t.IsScalar() ? t.Scalar() : std::string();
      if (v != "single" && v != "axes")
        fail(t, what + " triad must be 'single' (one colour) or 'axes' (x, y, z colours)" +
                    (v.empty() ? std::string() : " (got '" + v + "')"));
      s.single_colour_triad = v == "single";
    }
    return s;
  }

 private:
  const YamlReader& r_;
};

}  // namespace

void readStyles(const YAML::Node& root, StylesDescription& out, const YamlReader& reader) {
  const YAML::Node node = root[kStylesKey];
  if (!node) return;
  const StyleReader r(reader);
  r.keys(node, {"frames", "points", "vectors", "traces", "bodies", "ghost"}, "styles");
  for (const char* kind : {"frames", "points", "vectors", "traces", "bodies"}) {
    const YAML::Node group = node[kind];
    if (!group) continue;
    const std::string what = std::string("styles ") + kind;
    if (!group.IsMap()) r.fail(group, what + " must be a mapping of names to styles");
    for (const auto& kv : group) {
      if (!kv.first.IsScalar()) r.fail(kv.first, what + " keys must be names");
      StyleEntryDescription e;
      e.kind = kind;
      e.name = kv.first.Scalar();
      e.at = yamlLocation(kv.first);
      e.style = r.element(kv.second, kind, what + " " + e.name);
      out.entries.push_back(std::move(e));
    }
  }
  if (const YAML::Node g = node["ghost"]) {
    r.keys(g, {"opacity", "dash", "color", "times", "label"}, "styles ghost");
    if (g["opacity"]) out.ghost.opacity = r.opacity(g["opacity"], "styles ghost opacity");
    if (g["dash"]) out.ghost.dash_px = r.dash(g["dash"], "styles ghost dash");
    if (g["color"]) out.ghost.color = r.color(g["color"], "styles ghost color");
    if (g["times"]) out.ghost.time_labels = r.boolean(g["times"], "styles ghost times");
    if (const YAML::Node l = g["label"]) {
      // label: time (as times: true) or a coordinate, whose value labels each instant.
      if (!l.IsScalar() || l.Scalar().empty())
        r.fail(l, "styles ghost label must be time or a coordinate's name");
      const std::string what = l.Scalar();
      if (g["times"])
        r.fail(l, "styles ghost: label and times label the same instants, expected one of them");
      if (what == "time") {
        out.ghost.time_labels = true;
      } else {
        out.ghost_label = what;
        out.ghost_label_at = yamlLocation(l);
      }
    }
  }
}

void buildStyles(const StylesDescription& d, const std::string& source, Scene& scene) {
  const Model& m = scene.model;
  scene.styles = {};
  scene.styles.ghost = d.ghost;
  if (!d.ghost_label.empty()) {
    const int c = m.coordinateIndex(d.ghost_label);
    if (c < 0) {
      std::vector<std::string> names{"time"};
      for (const Coordinate& co : m.coordinates) names.push_back(co.name);
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      throw SceneError(source, d.ghost_label_at.line, d.ghost_label_at.column,
                       "styles ghost label '" + d.ghost_label +
                           "' is neither time nor a coordinate" + didYouMean(d.ghost_label, names) +
                           "; expected one of " + list);
    }
    GhostStyle& g = scene.styles.ghost;
    g.time_labels = true;
    g.label_coordinate = c;
    const auto [symbol, index] = symbolAndIndex(d.ghost_label);
    g.label_markup = index.empty() ? symbol : symbol + "_{" + index + "}";
    for (const Node& n : m.nodes)
      if (n.coordinate == c && n.joint == AxisJoint::Revolute) g.label_in_degrees = true;
  }
  for (const StyleEntryDescription& e : d.entries) {
    std::vector<std::string> names;
    int index = -1;
    std::map<int, ElementStyle>* into = nullptr;
    if (e.kind == "frames") {
      for (const auto& f : m.frames) names.push_back(f.name);
      index = m.frameIndex(e.name);
      into = &scene.styles.frames;
    } else if (e.kind == "points" || e.kind == "traces") {
      for (const auto& p : m.points) names.push_back(p.name);
      index = m.pointIndex(e.name);
      into = e.kind == "points" ? &scene.styles.points : &scene.styles.traces;
    } else if (e.kind == "vectors") {
      for (std::size_t i = 0; i < m.vectors.size(); ++i) {
        names.push_back(m.vectors[i].name);
        if (m.vectors[i].name == e.name) index = int(i);
      }
      into = &scene.styles.vectors;
    } else {
      for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
        names.push_back(scene.bodies[i].name);
        if (scene.bodies[i].name == e.name && index < 0) index = int(i);
      }
      into = &scene.styles.bodies;
    }
    if (index < 0) {
      const std::string singular =
          e.kind == "bodies" ? "body" : e.kind.substr(0, e.kind.size() - 1);
      throw SceneError(source, e.at.line, e.at.column,
                       "styles " + e.kind + ": no " + (e.kind == "traces" ? "point" : singular) +
                           " named '" + e.name + "'" + didYouMean(e.name, names));
    }
    if (e.kind == "bodies") {
      // Every body of that name (a frame's bodies share the frame's name by default).
      for (std::size_t i = 0; i < scene.bodies.size(); ++i)
        if (scene.bodies[i].name == e.name) (*into)[int(i)] = e.style;
    } else {
      (*into)[index] = e.style;
    }
  }
}

}  // namespace kinviz
