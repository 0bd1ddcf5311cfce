#pragma once
// The scene file's `camera:` mapping (docs/scene-format.md, "Camera"): projection, eye, target,
// up, half_height, fov, orbit azimuth and elevation, margin and the frame a still is framed on
// (focus). Read as text; built into Scene::camera (figure/camera_spec.hpp), anything left out
// chosen by the framing.

#include <yaml-cpp/yaml.h>

#include <optional>

#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

/// The top-level key of the camera mapping.
inline constexpr const char* kCameraKey = "camera";

/// `camera:` as written.
struct CameraDescription {
  std::optional<bool> orthographic;
  std::optional<SourceVector> eye, target, up;
  std::optional<SourceText> half_height, fov, azimuth, elevation, margin;
  std::optional<SourceText> focus;  ///< a frame name
  std::optional<bool> fit_arrows;   ///< fit: all (true) or mechanism (false)
};

/// Reads root["camera"] (if present) into `out`.
void readCamera(const YAML::Node& root, CameraDescription& out, const YamlReader& r);

/// Builds `camera` into b.scene.camera; call once the frames are built. A focus does not go
/// with a fixed eye or half_height.
void buildCamera(const CameraDescription& camera, BuildContext& b);

}  // namespace kinviz
