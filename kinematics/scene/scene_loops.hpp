#pragma once
// The scene file's `loops:` list (docs/scene-format.md, "Loops"): loop-closure constraints of
// closed chains, each joining a point of frame `a` to a point of frame `b` in some of the
// components x, y, z. Built into the model's loops; the loops' equations must match the
// coordinates marked {solve: ...} in number, and the loops must close at the start time.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;
struct SceneDescription;

/// The top-level key of the loops list.
inline constexpr const char* kLoopsKey = "loops";

/// One entry of `loops:` as written (its name numbered loop1, loop2, ... when not given).
struct LoopDescription {
  std::string name;
  SourceText frame_a, frame_b;
  std::optional<SourceVector> a, b;
  std::optional<std::vector<Axis>> components;
};

/// Reads root["loops"] (if present) into d.loops, d.loops_at and d.has_loops.
void readLoops(const YAML::Node& root, SceneDescription& d, const YamlReader& r);

/// Builds d.loops into b.scene.model.loops; call once the frames are built and the follows
/// resolved. Without loops no coordinate may be solved.
void buildLoops(const SceneDescription& d, BuildContext& b);

/// Checks that the loops close at the model's start time (the error names the --set overrides
/// that may be the cause); call once the model is complete.
void checkLoopsClose(const SceneDescription& d, const BuildContext& b);

}  // namespace kinviz
