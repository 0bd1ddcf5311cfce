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
#include "kinematics/scene/figure/graphical_spec.hpp"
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
  GraphicalSpec graphical;  ///< velocity/acceleration polygons, Kennedy (scene_graphical.hpp)
  SceneLabels labels;       ///< labels set in place of the generated ones
  /// "file:line: warning: ..." and "file:line: note: ..." lines for stderr: a motion beyond a
  /// URDF joint's limit, what a URDF file uses that kinviz ignores (urdf/urdf_scene.hpp)
  std::vector<std::string> notes;
};

/// One `--set NAME=VALUE`: a parameter value or, for a coordinate, a new motion expression.
struct Override {
  std::string name;
  std::string value;
};

/// Where the files a scene names are: the folder its relative paths start from (a URDF robot's
/// file) and the folders searched for the packages of a URDF's package:// meshes (docs/urdf.md).
struct SceneFiles {
  std::optional<std::string> folder;       ///< default: the scene file's own folder
  std::vector<std::string> package_paths;  ///< --package-path, in order (then ROS_PACKAGE_PATH)
};

/// Parses a scene from YAML text; `source` names it in error messages. Throws SceneError.
Scene parseScene(const std::string& yaml, const std::string& source,
                 const std::vector<Override>& overrides = {}, const SceneFiles& files = {});

/// Reads and parses a scene file: YAML, or a URDF robot (a name ending in .urdf). Throws
/// SceneError (also when the file cannot be read).
Scene loadSceneFile(const std::string& path, const std::vector<Override>& overrides = {},
                    const SceneFiles& files = {});

}  // namespace kinviz
