#include "kinematics/scene/scene_labels.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <string>
#include <utility>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/figure/label_overrides.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

namespace {

bool plainWord(const YAML::Node& value, std::initializer_list<const char*> words) {
  if (!value.IsScalar() || value.Tag() == "!") return false;
  for (const char* w : words)
    if (value.Scalar() == w) return true;
  return false;
}

// TEXT or false: the label's text, or no label.
void readText(const YAML::Node& value, LabelDescription& l, const YamlReader& r) {
  if (plainWord(value, {"false", "no", "off"})) {
    l.hidden = true;
    return;
  }
  if (plainWord(value, {"true", "yes", "on"}))
    r.fail(value, "labels: " + l.key.text +
                      " takes the label's text, false (no label) or {text, side, offset}, not true "
                      "(the generated label is the default)");
  l.markup = *r.optionalLabel(value, "labels: " + l.key.text);
}

}  // namespace

void readLabels(const YAML::Node& root, std::vector<LabelDescription>& out, const YamlReader& r) {
  const YAML::Node node = root[kLabelsKey];
  if (!node) return;
  if (!node.IsMap())
    r.fail(node,
           "labels must be a mapping of item: label text (or false, or {text, side, offset}), "
           "e.g. labels: {velocity.P: \"v_P\"}");
  for (const auto& kv : node) {
    LabelDescription l;
    l.key = r.name(kv.first, "labels key");
    const YAML::Node& value = kv.second;
    if (!value.IsMap()) {
      readText(value, l, r);
      out.push_back(std::move(l));
      continue;
    }
    const std::string what = "labels: " + l.key.text;
    r.checkKeys(value, {"text", "side", "offset"}, what);
    if (value["text"]) readText(value["text"], l, r);
    if (value["side"]) {
      l.side = r.name(value["side"], what + " side");
      if (!labelSideNamed(l.side->text)) {
        std::string sides;
        for (const std::string& n : labelSideNames()) sides += (sides.empty() ? "" : ", ") + n;
        r.fail(value["side"], what + " side '" + l.side->text + "' is not a side" +
                                  didYouMean(l.side->text, labelSideNames()) +
                                  "; expected one of " + sides);
      }
    }
    if (value["offset"]) {
      l.offset = r.vec3(value["offset"], what + " offset");
      if (l.offset->components.size() != 2)
        r.fail(value["offset"], what + " offset has " +
                                    std::to_string(l.offset->components.size()) +
                                    " numbers, expected [x, y] in pixels (x right, y down)");
    }
    out.push_back(std::move(l));
  }
}

namespace {

// Every key the scene's items can be labelled by.
std::vector<std::string> targets(const Scene& s) {
  const Model& m = s.model;
  const DisplaySpec& show = s.show;
  std::vector<std::string> out;
  for (int p : show.points) out.push_back("point." + m.points[p].name);
  if (show.vectors)
    for (const VectorSpec& v : m.vectors) out.push_back("vector." + v.name);
  for (int p : show.velocity) out.push_back("velocity." + m.points[p].name);
  for (int p : show.acceleration) out.push_back("acceleration." + m.points[p].name);
  for (int f : show.angular_velocity) out.push_back("angular_velocity." + m.frames[f].name);
  for (int f : show.icr) out.push_back("icr." + m.frames[f].name);
  for (const VelocitySum& sum : show.velocity_sums) {
    const std::string q = "velocity_sum." + m.points[sum.point].name;
    out.push_back(q + ".base");
    out.push_back(q + ".relative");
  }
  for (int c : show.dynamics.torques) out.push_back("torque." + m.coordinates[c].name);
  return out;
}

// "show: acceleration" for a key of a known kind ("acceleration.P"), else "".
std::string showKeyOf(const std::string& key) {
  static const std::vector<std::pair<std::string, std::string>> kinds = {
      {"point", "points"},
      {"vector", "vectors"},
      {"velocity", "velocity"},
      {"acceleration", "acceleration"},
      {"angular_velocity", "angular_velocity"},
      {"icr", "icr"},
      {"velocity_sum", "velocity_sum"},
      {"torque", "torques"}};
  const std::string kind = key.substr(0, key.find('.'));
  for (const auto& [k, show] : kinds)
    if (k == kind && key.size() > kind.size()) return "show: " + show;
  return "";
}

std::string expectedKeys(const std::vector<std::string>& all) {
  if (all.empty())
    return "the scene draws no labelled item (show: points, vectors, velocity, acceleration, "
           "angular_velocity, icr, velocity_sum, torques)";
  std::string keys;
  const std::size_t shown = std::min<std::size_t>(all.size(), 8);
  for (std::size_t i = 0; i < shown; ++i) keys += (i > 0 ? ", " : "") + all[i];
  if (shown < all.size()) keys += ", ... (" + std::to_string(all.size()) + " in all)";
  return "expected one of " + keys;
}

}  // namespace

void buildLabels(const std::vector<LabelDescription>& labels, BuildContext& b) {
  if (labels.empty()) return;
  const std::vector<std::string> keys = targets(b.scene);
  for (const LabelDescription& l : labels) {
    if (std::find(keys.begin(), keys.end(), l.key.text) == keys.end()) {
      const std::string show = showKeyOf(l.key.text);
      b.fail(l.key.at, "labels: '" + l.key.text + "' names no " +
                           (show.empty() ? "labelled item of the scene" : "item of " + show) +
                           didYouMean(l.key.text, keys) + ", " + expectedKeys(keys));
    }
    LabelOverride& o = b.scene.labels.items[l.key.text];
    o.hidden = l.hidden;
    if (l.markup) o.markup = l.markup->text;
    if (l.side) o.side = labelSideNamed(l.side->text);
    if (l.offset) {
      const std::string what = "labels: " + l.key.text + " offset";
      o.offset_x = b.number(l.offset->components[0], what);
      o.offset_y = b.number(l.offset->components[1], what);
      if (std::abs(o.offset_x) > 1000 || std::abs(o.offset_y) > 1000)
        b.fail(l.offset->components[std::abs(o.offset_x) > 1000 ? 0 : 1].at,
               what + " moves the label too far, expected at most 1000 pixels each way");
    }
  }
}

}  // namespace kinviz
