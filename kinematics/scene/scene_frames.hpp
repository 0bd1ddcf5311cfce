#pragma once
// The scene file's `frames:` list (docs/scene-format.md, "Frames and joints"): each frame's name,
// label, parent (I by default), placement (position, rotation) in its parent, joint
// (joints/joint.hpp) and inertia (scene_dynamics.hpp). Read in file order; built in the order of
// repeated scans that place every frame whose parent is placed, each frame's joint expanded into
// the model's nodes. Unknown parents, duplicate names and cycles of parents are SceneError at their
// place.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <vector>

#include "kinematics/scene/joints/joint.hpp"
#include "kinematics/scene/scene_dynamics.hpp"
#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

/// The top-level key of the frames list.
inline constexpr const char* kFramesKey = "frames";

/// One entry of `frames:` as written.
struct FrameDescription {
  SourceText name;
  std::optional<SourceText> label;
  std::optional<SourceText> parent;
  std::optional<SourceVector> position;
  std::optional<RotationDescription> rotation;
  JointDescription joint;
  std::optional<InertiaDescription> inertia;  ///< (scene_dynamics.hpp)
  SourceLocation at;
};

/// Reads root["frames"] (if present) into `out`: every frame's keys and name first, then each
/// frame's values.
void readFrames(const YAML::Node& root, std::vector<FrameDescription>& out, const YamlReader& r);

/// Builds the inertial frame I and `frames` into b.scene.model (frames, nodes, the joints'
/// coordinates and mobile bases), each frame after its parent.
void buildFrames(const std::vector<FrameDescription>& frames, BuildContext& b);

}  // namespace kinviz
