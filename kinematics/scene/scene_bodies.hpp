#pragma once
// The scene file's `bodies:` list (docs/scene-format.md, "Points, vectors, bodies"): the solids
// the pictures draw on frames (figure/body_spec.hpp), each a shape with its dimensions, a
// placement in its frame and a colour; `mass` or `density` are dynamics keys
// (scene_dynamics.hpp). Read with the shape decoded; built into Scene::bodies, dimensions
// positive and the frame resolved.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <vector>

#include "kinematics/scene/figure/body_spec.hpp"
#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

/// The longest mesh `file:` of a body, in bytes (docs/limits.md).
inline constexpr std::size_t kMaxMeshPathLength = 4096;

/// The top-level key of the bodies list.
inline constexpr const char* kBodiesKey = "bodies";

/// One entry of `bodies:` as written.
struct BodyDescription {
  std::optional<SourceText> name;
  SourceText frame;
  BodyShape shape = BodyShape::Box;
  std::optional<SourceVector> size, from, to, position;
  std::optional<SourceText> radius, length, width;
  std::optional<RotationDescription> rotation;
  std::optional<ColorDescription> color;
  std::optional<SourceText> mass, density;  ///< (scene_dynamics.hpp)
  std::optional<SourceText> file;           ///< mesh: the file, relative to the scene's folder
  std::optional<SourceText> scale;          ///< mesh: one factor, or
  std::optional<SourceVector> scale_xyz;    ///< mesh: a factor per axis
  SourceLocation at;
};

/// Reads root["bodies"] (if present) into `out`.
void readBodies(const YAML::Node& root, std::vector<BodyDescription>& out, const YamlReader& r);

/// Builds `bodies` into b.scene.bodies, in their order; call once the frames are built. A mesh
/// body's file is loaded here (kinematics/scene/mesh/mesh_cache.hpp), relative to the folder of
/// the scene file; a file that cannot be used is an error at its `file:` key.
void buildBodies(const std::vector<BodyDescription>& bodies, BuildContext& b);

}  // namespace kinviz
