#pragma once
// The scene format's `panels:` key (docs/scene-format.md, "Panels"): a figure made of several
// pictures of the scene, each at its own time with its own triads, faded triads, layers, camera
// orbit and caption, optional arrows from one panel to the next and a title:
//
//   panels:
//     title: "z-x-z Euler angles"
//     columns: 4                       # panels per row (default: all in one row)
//     hide: [angular_velocity]         # layers every panel leaves out
//     list:
//       - {time: 0, frames: [I], caption: "I"}
//       - {time: 1.05, frames: ["B'"], ghost: [I], arrow: "R_z(psi)", caption: "B'",
//          annotations: [{type: angle, from: I.x, to: "B'.x", label: psi}]}  # this panel only
//
// The reader checks the structure (readScenePanels, called by scene_yaml.cpp); the builder
// resolves frame names and numbers into Scene::panels (buildScenePanels, called by
// scene_builder.cpp). Errors are SceneError at the offending node.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_annotations.hpp"
#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct SceneDescription;

/// The top-level key.
inline constexpr const char* kPanelsKey = "panels";
/// Most panels of one figure (docs/limits.md).
inline constexpr int kMaxPanels = 24;

struct PanelDescription {
  SourceLocation at;
  std::optional<SourceText> time;
  std::optional<std::vector<SourceText>> frames;
  std::vector<SourceText> ghosts;
  std::optional<SourceText> caption, arrow;
  std::vector<SourceText> hide;
  std::optional<SourceText> azimuth, elevation;
  std::vector<AnnotationDescription> annotations;  ///< the panel's own (scene_annotations.hpp)
};

struct PanelsDescription {
  SourceLocation at;
  std::optional<SourceText> title, columns;
  std::vector<SourceText> hide;
  std::vector<PanelDescription> panels;
};

/// Reads root["panels"] (if present) into d.panels.
void readScenePanels(const YAML::Node& root, SceneDescription& d, const YamlReader& r);

/// Resolves d.panels into scene.panels; call once the frames are built.
void buildScenePanels(const SceneDescription& d, Scene& scene, const NumberCompiler& number);

}  // namespace kinviz
