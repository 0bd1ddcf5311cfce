#include "kinematics/scene/scene_panels.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/figure/label_syntax.hpp"
#include "kinematics/scene/scene_annotations.hpp"
#include "kinematics/scene/scene_description.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

namespace {

[[noreturn]] void fail(const std::string& source, const SourceLocation& at,
                       const std::string& message) {
  failAt(source, at, message);
}

SourceText scalar(const YamlReader& r, const YAML::Node& node, const std::string& what,
                  std::size_t max_length = kMaxNameLength) {
  return r.boundedScalar(node, what, " must be a single value", max_length);
}

std::optional<SourceText> optionalScalar(const YamlReader& r, const YAML::Node& node,
                                         const std::string& what,
                                         std::size_t max_length = kMaxNameLength) {
  if (!node) return std::nullopt;
  return scalar(r, node, what, max_length);
}

// A title, caption or arrow text in the label markup (its groups and quotes closed).
std::optional<SourceText> optionalLabel(const YamlReader& r, const YAML::Node& node,
                                        const std::string& what) {
  std::optional<SourceText> l = optionalScalar(r, node, what, kMaxTextLength);
  if (l) checkLabelSyntax(r.source(), l->text, l->at, l->quoted, what);
  return l;
}

std::vector<SourceText> names(const YamlReader& r, const YAML::Node& node,
                              const std::string& what) {
  if (!node.IsSequence()) r.fail(node, what + " must be a list of names, e.g. [I, B]");
  std::vector<SourceText> out;
  for (const auto& n : node) out.push_back(scalar(r, n, what));
  return out;
}

std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

void readScenePanels(const YAML::Node& root, SceneDescription& d, const YamlReader& r) {
  const YAML::Node node = root[kPanelsKey];
  if (!node) return;
  r.checkKeys(node, {"title", "columns", "hide", "list"}, "panels", KeyNameMessage::MustBeName);
  auto p = std::make_shared<PanelsDescription>();
  p->at = yamlLocation(node);
  p->title = optionalLabel(r, node["title"], "panels title");
  p->columns = optionalScalar(r, node["columns"], "panels columns");
  if (const YAML::Node h = node["hide"]) p->hide = names(r, h, "panels hide");
  const YAML::Node list = node["list"];
  if (!list) r.fail(node, "panels needs the key 'list' (the panels, left to right)");
  if (!list.IsSequence() || list.size() == 0)
    r.fail(list, "panels list must be a list of panels {time, frames, caption, ...}");
  if (list.size() > std::size_t(kMaxPanels))
    r.fail(list, "panels list has " + std::to_string(list.size()) + " panels, expected at most " +
                     std::to_string(kMaxPanels) + " (see docs/limits.md)");
  for (const auto& e : list) {
    r.checkKeys(e,
                {"time", "frames", "ghost", "caption", "arrow", "hide", "azimuth", "elevation",
                 kAnnotationsKey},
                "a panel", KeyNameMessage::MustBeName);
    PanelDescription pd;
    pd.at = yamlLocation(e);
    pd.time = optionalScalar(r, e["time"], "panel time");
    if (const YAML::Node f = e["frames"]) pd.frames = names(r, f, "panel frames");
    if (const YAML::Node g = e["ghost"]) pd.ghosts = names(r, g, "panel ghost");
    pd.caption = optionalLabel(r, e["caption"], "panel caption");
    pd.arrow = optionalLabel(r, e["arrow"], "panel arrow");
    if (const YAML::Node h = e["hide"]) pd.hide = names(r, h, "panel hide");
    pd.azimuth = optionalScalar(r, e["azimuth"], "panel azimuth (degrees)");
    pd.elevation = optionalScalar(r, e["elevation"], "panel elevation (degrees)");
    readAnnotations(e, pd.annotations, r);
    p->panels.push_back(std::move(pd));
  }
  d.panels = std::move(p);
}

void buildScenePanels(const SceneDescription& d, Scene& scene, const NumberCompiler& number) {
  if (!d.panels) return;
  const PanelsDescription& p = *d.panels;
  const std::string& source = d.source;
  const auto frame = [&](const SourceText& n, const std::string& what) {
    const int i = scene.model.frameIndex(n.text);
    if (i < 0) {
      std::vector<std::string> all;
      for (const auto& f : scene.model.frames) all.push_back(f.name);
      fail(source, n.at,
           what + " '" + excerpt(n.text) + "' is not a frame" + didYouMean(n.text, all) +
               ", expected one of: " + joined(all));
    }
    return i;
  };
  const auto frames = [&](const std::vector<SourceText>& list, const std::string& what) {
    std::vector<int> out;
    for (const SourceText& n : list) out.push_back(frame(n, what));
    return out;
  };
  ScenePanels& out = scene.panels;
  if (p.title) out.title = p.title->text;
  if (p.columns) {
    const double c = number(*p.columns, "panels columns");
    if (!(c >= 1) || c != std::floor(c) || c > kMaxPanels)
      fail(source, p.columns->at,
           "panels columns must be a whole number of panels per row, 1.." +
               std::to_string(kMaxPanels) + " (got " + excerpt(p.columns->text) + ")");
    out.columns = int(c);
  }
  for (std::size_t k = 0; k < p.panels.size(); ++k) {
    const PanelDescription& pd = p.panels[k];
    ScenePanel panel;
    if (!pd.time) fail(source, pd.at, "a panel needs the key 'time' (the instant it shows, s)");
    panel.time = number(*pd.time, "panel time");
    const Model& m = scene.model;
    if (panel.time < m.start_time || panel.time > m.end_time)
      fail(source, pd.time->at,
           "panel time " + excerpt(pd.time->text) + " is outside the scene's time span, expected " +
               "a time from " + text(m.start_time) + " to " + text(m.end_time) + " s");
    if (pd.frames) panel.frames = frames(*pd.frames, "panel frame");
    panel.ghosts = frames(pd.ghosts, "panel ghost frame");
    if (pd.caption) panel.caption = pd.caption->text;
    if (pd.arrow) {
      if (k == 0)
        fail(source, pd.arrow->at,
             "the first panel has no panel before it to draw an arrow from, expected 'arrow' on "
             "a later panel");
      panel.arrow = pd.arrow->text;
    }
    for (const SourceText& h : p.hide) panel.hide.push_back({h.text, h.at});
    for (const SourceText& h : pd.hide) panel.hide.push_back({h.text, h.at});
    if (pd.azimuth) panel.azimuth_deg = number(*pd.azimuth, "panel azimuth");
    if (pd.elevation) {
      panel.elevation_deg = number(*pd.elevation, "panel elevation");
      if (std::abs(*panel.elevation_deg) > 90)
        fail(source, pd.elevation->at, "panel elevation must be between -90 and 90 degrees");
    }
    panel.annotations = buildAnnotationList(pd.annotations, source, scene, number);
    out.panels.push_back(std::move(panel));
  }
}

}  // namespace kinviz
