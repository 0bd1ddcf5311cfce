#pragma once
// The scene file's `graphical:` mapping (docs/scene-format.md, "Graphical methods"): the
// velocity and acceleration polygons (`polygons: {links: [{body, points}], sliding: [{point,
// on}]}`), Kennedy's construction (`instant_centres: [frames]`) and the curvature of a link's
// motion (`curvature: {body, points}`) of a planar mechanism. Read
// with the names as written; built into Scene::graphical (figure/graphical_spec.hpp) once the
// frames, points and loops exist: a scene whose motion leaves the xy plane, or a point not on
// its body, is an error at its place in the file.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <vector>

#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

/// The top-level key.
inline constexpr const char* kGraphicalKey = "graphical";

/// `graphical:` as written.
struct GraphicalDescription {
  bool present = false;
  SourceLocation at;
  struct Link {
    SourceText body;
    std::vector<SourceText> points;
    SourceLocation at;
  };
  struct Sliding {
    SourceText point, on;
  };
  std::vector<Link> links;
  std::vector<Sliding> sliding;
  SourceLocation polygons_at;
  std::optional<std::vector<SourceText>> instant_centres;
  SourceLocation instant_centres_at;
  struct Curvature {
    SourceText body;
    std::vector<SourceText> points;
  };
  std::optional<Curvature> curvature;
};

/// Reads root["graphical"] (if present) into `out`.
void readGraphical(const YAML::Node& root, GraphicalDescription& out, const YamlReader& r);

/// Builds it into b.scene.graphical; call once frames, points, loops and quadrotors are built.
void buildGraphical(const GraphicalDescription& d, BuildContext& b);

}  // namespace kinviz
