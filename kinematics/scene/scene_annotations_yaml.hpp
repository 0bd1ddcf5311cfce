#pragma once
// The YAML reader of the scene file's `annotations:` list (docs/scene-format.md,
// "Annotations"): each entry a mapping with a `type` (angle, right_angle, text, title, caption,
// dimension, point_label, ground, pin, slider_guide) and the keys of that type, into the scene
// description. It checks only the structure (which keys, scalars or lists); the builder
// (scene_annotations.hpp) resolves the names and compiles the numbers. Called by the scene
// reader (scene_yaml.cpp); errors are SceneError at the offending node.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "kinematics/scene/figure/annotation_description.hpp"

namespace kinviz {

/// The top-level key of the annotations list.
inline constexpr const char* kAnnotationsKey = "annotations";

/// Reads root["annotations"] (if present) into `out`.
void readAnnotations(const YAML::Node& root, std::vector<AnnotationDescription>& out,
                     const std::string& source);

}  // namespace kinviz
