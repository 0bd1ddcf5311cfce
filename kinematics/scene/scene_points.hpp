#pragma once
// The scene file's `points:` and `vectors:` lists (docs/scene-format.md, "Points, vectors,
// bodies"): points fixed in frames (I by default) at a position, and vectors between two points
// (named r_PQ by default) expressed in a frame. Read with their places; built into the model's
// points and vectors, names resolved (a "did you mean" when unknown).

#include <yaml-cpp/yaml.h>

#include <optional>
#include <vector>

#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

/// The top-level keys of the points and vectors lists.
inline constexpr const char* kPointsKey = "points";
inline constexpr const char* kVectorsKey = "vectors";

/// One entry of `points:` as written.
struct PointDescription {
  SourceText name;
  std::optional<SourceText> label;
  std::optional<SourceText> frame;
  std::optional<SourceVector> position;
  std::optional<SourceText> contact;  ///< `contact: W`: the contact point of rolling frame W
};

/// One entry of `vectors:` as written.
struct VectorDescription {
  std::optional<SourceText> name, label, in;
  SourceText from, to;
};

/// Reads root["points"] (if present) into `out`.
void readPoints(const YAML::Node& root, std::vector<PointDescription>& out, const YamlReader& r);
/// Reads root["vectors"] (if present) into `out`.
void readVectors(const YAML::Node& root, std::vector<VectorDescription>& out, const YamlReader& r);

/// Builds `points` into b.scene.model.points; call once the frames are built.
void buildPoints(const std::vector<PointDescription>& points, BuildContext& b);
/// Builds `vectors` into b.scene.model.vectors; call once the points are built.
void buildVectors(const std::vector<VectorDescription>& vectors, BuildContext& b);

}  // namespace kinviz
