#pragma once
// URDF robots in scenes (docs/urdf.md): a URDF file as a whole scene (its links' frames shown,
// the default pose, gravity along -z, the camera fitted), and the `robot:` key of a YAML scene,
//   robot: {urdf: FILE, parent: FRAME, motion: {JOINT: MOTION, ...}}
// whose links become frames (and whose joints coordinates) that the rest of the scene names like
// its own: points and vectors on links, motions by joint names (any motion of
// docs/scene-format.md), show, styles, labels, panels. FILE is relative to the scene file's
// folder; the root link is fixed on FRAME (default I). After the build, a motion beyond a joint's
// <limit> is a warning (urdf_limits.hpp).

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>

#include "kinematics/scene/scene_description.hpp"
#include "kinematics/scene/urdf/urdf_robot.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

/// The top-level key of a URDF robot in a scene file.
inline constexpr const char* kRobotKey = "robot";

/// True if `path` names a URDF file (ends in .urdf, any case).
bool isUrdfPath(const std::string& path);

/// The description of the scene that is the URDF file at `path` alone (`source` for messages).
SceneDescription urdfSceneDescription(const std::string& path, const std::string& source,
                                      const UrdfOptions& options);

/// Reads root["robot"] (if present): loads the URDF relative to `folder` and puts its frames
/// and bodies first into `scene`, with the motions written for its joints.
void readRobot(const YAML::Node& root, SceneDescription& scene, const std::string& folder,
               const UrdfOptions& options, const YamlReader& r);

/// After the whole scene file is read: a robot's scene has gravity along -z unless `gravity` is
/// given, and is not planar unless `show: {planar: true}` says so.
void applyRobotDefaults(const YAML::Node& root, SceneDescription& scene);

/// Builds what the robot adds beyond frames and bodies (its meshes, the notes of what the file
/// uses that kinviz ignores); call once the bodies are built.
void buildRobot(const SceneDescription& d, BuildContext& b);

}  // namespace kinviz
