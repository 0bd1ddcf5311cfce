#pragma once
// The scene file's `parameters:` (docs/scene-format.md, "Top-level keys"): named numbers that the
// scene's numbers and expressions use, each one replaceable by `--set NAME=VALUE`. Read as
// (name, value) texts in file order; built into Scene::parameters in that order, an override's
// value compiled in place of the written one (its errors placed in "NAME=VALUE").

#include <yaml-cpp/yaml.h>

#include <utility>
#include <vector>

#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

/// The top-level key of the parameters mapping.
inline constexpr const char* kParametersKey = "parameters";

/// The parameters as written: (name, value) in file order.
using ParametersDescription = std::vector<std::pair<SourceText, SourceText>>;

/// Reads root["parameters"] (if present) into `out`; t, pi, e and deg are reserved names.
void readParameters(const YAML::Node& root, ParametersDescription& out, const YamlReader& r);

/// Compiles `parameters` in file order into b.scene.parameters (each may use those before it).
void buildParameters(const ParametersDescription& parameters, BuildContext& b);

}  // namespace kinviz
