#include "kinematics/scene/scene_labels.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

void readLabels(const YAML::Node& root, std::vector<LabelDescription>& out, const YamlReader& r) {
  const YAML::Node node = root[kLabelsKey];
  if (!node) return;
  if (!node.IsMap())
    r.fail(node,
           "labels must be a mapping of item: label text (or false), e.g. "
           "labels: {velocity.P: \"v_P\"}");
  for (const auto& kv : node) {
    LabelDescription l;
    l.key = r.name(kv.first, "labels key");
    const YAML::Node& value = kv.second;
    const bool plain = value.IsScalar() && value.Tag() != "!";
    if (plain && (value.Scalar() == "false" || value.Scalar() == "no" || value.Scalar() == "off")) {
      l.hidden = true;
    } else {
      if (plain && (value.Scalar() == "true" || value.Scalar() == "yes" || value.Scalar() == "on"))
        r.fail(value, "labels: " + l.key.text +
                          " takes the label's text or false (no label), not true (the generated "
                          "label is the default)");
      l.markup = *r.optionalLabel(value, "labels: " + l.key.text);
    }
    out.push_back(std::move(l));
  }
}

namespace {

// Every key the scene's items can be labelled by, with where its override goes.
struct LabelTarget {
  std::string key;
  std::map<int, LabelOverride>* labels;
  int index;
};

std::vector<LabelTarget> targets(Scene& s) {
  const Model& m = s.model;
  const DisplaySpec& show = s.show;
  SceneLabels& l = s.labels;
  std::vector<LabelTarget> out;
  for (int p : show.velocity) out.push_back({"velocity." + m.points[p].name, &l.velocity, p});
  for (int p : show.acceleration)
    out.push_back({"acceleration." + m.points[p].name, &l.acceleration, p});
  for (int f : show.angular_velocity)
    out.push_back({"angular_velocity." + m.frames[f].name, &l.angular_velocity, f});
  for (int f : show.icr) out.push_back({"icr." + m.frames[f].name, &l.icr, f});
  for (const VelocitySum& sum : show.velocity_sums) {
    const std::string q = "velocity_sum." + m.points[sum.point].name;
    out.push_back({q + ".base", &l.sum_base, sum.point});
    out.push_back({q + ".relative", &l.sum_relative, sum.point});
  }
  for (int c : show.dynamics.torques)
    out.push_back({"torque." + m.coordinates[c].name, &l.torque, c});
  return out;
}

// "show: acceleration" for a key of a known kind ("acceleration.P"), else "".
std::string showKeyOf(const std::string& key) {
  static const std::vector<std::pair<std::string, std::string>> kinds = {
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

std::string expectedKeys(const std::vector<LabelTarget>& all) {
  if (all.empty())
    return "the scene draws no item with a generated label (show: velocity, acceleration, "
           "angular_velocity, icr, velocity_sum, torques)";
  std::string keys;
  const std::size_t shown = std::min<std::size_t>(all.size(), 8);
  for (std::size_t i = 0; i < shown; ++i) keys += (i > 0 ? ", " : "") + all[i].key;
  if (shown < all.size()) keys += ", ... (" + std::to_string(all.size()) + " in all)";
  return "expected one of " + keys;
}

}  // namespace

void buildLabels(const std::vector<LabelDescription>& labels, BuildContext& b) {
  if (labels.empty()) return;
  const std::vector<LabelTarget> all = targets(b.scene);
  std::vector<std::string> keys;
  for (const LabelTarget& t : all) keys.push_back(t.key);
  for (const LabelDescription& l : labels) {
    const LabelTarget* target = nullptr;
    for (const LabelTarget& t : all)
      if (t.key == l.key.text) target = &t;
    if (!target) {
      const std::string show = showKeyOf(l.key.text);
      b.fail(l.key.at, "labels: '" + l.key.text + "' names no " +
                           (show.empty() ? "labelled item of the scene" : "item of " + show) +
                           didYouMean(l.key.text, keys) + ", " + expectedKeys(all));
    }
    LabelOverride& o = (*target->labels)[target->index];
    o.hidden = l.hidden;
    o.markup = l.markup.text;
  }
}

}  // namespace kinviz
