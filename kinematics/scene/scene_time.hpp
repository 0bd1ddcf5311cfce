#pragma once
// The scene file's `time:` (docs/scene-format.md, "Top-level keys"): the span of the motion
// (start, end), the frame rate of animations (fps), the RK4 step of the mobile bases (step) and
// the default instants of `kinviz figure` (figure: a time or a list). Read as text; built into
// the model's time span and step, Scene::fps and Scene::figure_times.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <vector>

#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

/// The top-level key of the time mapping.
inline constexpr const char* kTimeKey = "time";

/// `time:` as written.
struct TimeDescription {
  bool present = false;
  SourceLocation at;
  std::optional<SourceText> start, end, fps, step;
  std::vector<SourceText> figure;
};

/// Reads root["time"] (if present) into `out`.
void readTime(const YAML::Node& root, TimeDescription& out, const YamlReader& r);

/// Compiles `time` into b.scene (end after start, fps and step positive).
void buildTime(const TimeDescription& time, BuildContext& b);

}  // namespace kinviz
