#pragma once
// The YAML reader of scene files: YAML text -> SceneDescription (scene_description.hpp). It
// checks the structure (keys, lists, mappings, keywords such as joint types and shapes) and
// keeps every value's file:line:col; giving the values meaning is the builder's job
// (scene_builder.hpp). It reads the key families in turn with the shared toolkit of
// yaml_reader.hpp. Errors are SceneError at the offending node.

#include <string>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_description.hpp"

namespace kinviz {

/// Reads the YAML text of a scene file; `source` names it in error messages. Throws SceneError.
/// `files` says where a URDF robot's file is looked for.
SceneDescription readSceneYaml(const std::string& yaml, const std::string& source,
                               const SceneFiles& files = {});

}  // namespace kinviz
