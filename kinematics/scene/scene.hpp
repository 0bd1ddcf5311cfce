#pragma once
// A scene: the mechanism model plus what the pictures show (bodies, layers, camera hints),
// read from a YAML scene file (docs/scene-format.md).

#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kinematics/multibody/model.hpp"
#include "kinematics/multibody/scene_error.hpp"
#include "kinematics/scene/figure/annotation.hpp"
#include "kinematics/scene/figure/body_spec.hpp"
#include "kinematics/scene/figure/camera_spec.hpp"
#include "kinematics/scene/figure/display_spec.hpp"
#include "kinematics/scene/figure/element_style.hpp"
#include "kinematics/scene/figure/label_overrides.hpp"
#include "kinematics/scene/figure/panels_spec.hpp"

namespace kinviz {

/// A loaded scene.
struct Scene {
  std::string name;
  std::string title;
  std::string description;
  std::string source;  ///< file name or "builtin:NAME" for messages
  std::map<std::string, double, std::less<>> parameters;
  Model model;
  std::vector<BodySpec> bodies;
  DisplaySpec show;
  CameraSpec camera;
  double fps = 30.0;
  std::vector<double> figure_times;     ///< default times of `kinviz figure`
  std::vector<Annotation> annotations;  ///< the figure's annotations (annotation.hpp)
  ScenePanels panels;                   ///< `kinviz figure` as panels (scene_panels.hpp)
  SceneStyles styles;                   ///< per-element drawing styles (element_style.hpp)
  SceneLabels labels;                   ///< labels set in place of the generated ones
};

/// One `--set NAME=VALUE`: a parameter value or, for a coordinate, a new motion expression.
struct Override {
  std::string name;
  std::string value;
};

/// Parses a scene from YAML text; `source` names it in error messages. Throws SceneError.
Scene parseScene(const std::string& yaml, const std::string& source,
                 const std::vector<Override>& overrides = {});

/// Reads and parses a scene file. Throws SceneError (also when the file cannot be read).
Scene loadSceneFile(const std::string& path, const std::vector<Override>& overrides = {});

}  // namespace kinviz
