#pragma once
// The model builder: SceneDescription (as read from a file) -> Scene (Model, bodies, display,
// camera). It compiles every number and expression with the scene parameters, applies the
// --set overrides, resolves names (frames, points, coordinates, mobile-base signals), expands
// joints into nodes and checks the mechanism (finite motions, loops that close). Each key
// family builds its part with the shared build context (build_context.hpp). Errors are
// SceneError at the description's source locations.

#include <vector>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_description.hpp"

namespace kinviz {

/// Builds the scene described by `description`. Throws SceneError.
Scene buildScene(const SceneDescription& description, const std::vector<Override>& overrides = {});

}  // namespace kinviz
