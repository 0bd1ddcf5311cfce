#pragma once
// A scene file as written, before any meaning is given to it: the plain description that the
// YAML reader (scene_yaml.cpp) produces and the model builder (scene_builder.cpp) turns into a
// Model and a Scene. Every value keeps where it was written (line and column, 1-based), so the
// builder reports its errors there. Numbers stay text: they are expressions of the scene
// parameters, compiled by the builder. Names and keywords (joint types, shapes, axes, yes/no)
// are already decoded into enums, and the structure (which keys, lists, mappings) is checked.
//
// Each key family declares its part of the description with its reader and its builder:
// scene_parameters, scene_time, scene_frames (with joints/ and scene_motion), scene_points
// (points and vectors), scene_bodies, scene_loops, scene_show, scene_camera, scene_dynamics,
// scene_quadrotor, scene_annotations, scene_panels, scene_styles, scene_labels and
// scene_graphical; the values they are made of are scene_values.hpp's.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/scene/scene_annotations.hpp"
#include "kinematics/scene/scene_bodies.hpp"
#include "kinematics/scene/scene_camera.hpp"
#include "kinematics/scene/scene_dynamics.hpp"
#include "kinematics/scene/scene_frames.hpp"
#include "kinematics/scene/scene_graphical.hpp"
#include "kinematics/scene/scene_labels.hpp"
#include "kinematics/scene/scene_loops.hpp"
#include "kinematics/scene/scene_parameters.hpp"
#include "kinematics/scene/scene_points.hpp"
#include "kinematics/scene/scene_show.hpp"
#include "kinematics/scene/scene_styles.hpp"
#include "kinematics/scene/scene_time.hpp"
#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

struct PanelsDescription;  // scene_panels.hpp
struct UrdfRobot;          // urdf/urdf_robot.hpp

/// A whole scene file as written.
struct SceneDescription {
  std::string source;  ///< the file name (or "builtin:NAME") for messages
  std::optional<std::string> name, title, description;
  ParametersDescription parameters;  ///< (name, value) in file order
  TimeDescription time;
  std::vector<FrameDescription> frames;
  std::vector<PointDescription> points;
  std::vector<VectorDescription> vectors;
  std::vector<BodyDescription> bodies;
  std::vector<LoopDescription> loops;
  SourceLocation loops_at;
  bool has_loops = false;
  ShowDescription show;
  CameraDescription camera;
  std::optional<SourceVector> gravity;  ///< (scene_dynamics.hpp)
  /// simulation: {integrator: rk4 | semi_implicit_euler, step: h} (scene_dynamics.hpp)
  std::optional<SourceText> integrator, simulation_step;
  /// quadrotors: one mapping each, flattened to key paths ("mass", "control.position.1"); the
  /// path "" holds the mapping's own place (scene_quadrotor.hpp)
  std::vector<std::map<std::string, SourceText>> quadrotors;
  std::vector<AnnotationDescription> annotations;   ///< (scene_annotations.hpp)
  std::shared_ptr<const PanelsDescription> panels;  ///< panels: (scene_panels.hpp)
  StylesDescription styles;                         ///< (scene_styles.hpp)
  GraphicalDescription graphical;                   ///< (scene_graphical.hpp)
  std::vector<LabelDescription> labels;             ///< (scene_labels.hpp)
  /// robot: {urdf: FILE} or a URDF file itself (urdf/urdf_scene.hpp); its frames and bodies
  /// are already in `frames` and `bodies`
  std::shared_ptr<const UrdfRobot> robot;
  SourceLocation robot_at;
};

}  // namespace kinviz
