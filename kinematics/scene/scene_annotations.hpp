#pragma once
// The model builder's part for the scene file's `annotations:` list (read by
// scene_annotations_yaml.hpp): resolves the names of points, frames, vectors and coordinates,
// parses directions (`F1.x`, `-I.y`, a vector's name, `v(P)`, `a(P)`, a line `[P, Q]`) and
// places (a point, a frame's origin, `[x, y, z]` in I), compiles the numbers and checks what
// each type needs, into Scene::annotations (kinematics/scene/figure/annotation.hpp). Unknown names
// are a SceneError at their place with a "did you mean".

#include <vector>

#include "kinematics/scene/figure/annotation_description.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_dynamics.hpp"

namespace kinviz {

/// Builds `descriptions` into scene.annotations; call once the frames, points, vectors and
/// bodies are built. `source` names the file in errors.
void buildAnnotations(const std::vector<AnnotationDescription>& descriptions,
                      const std::string& source, Scene& scene, const NumberCompiler& number);

/// The annotations of `descriptions` built against scene's model (a panel's own list, say),
/// without storing them.
std::vector<Annotation> buildAnnotationList(const std::vector<AnnotationDescription>& descriptions,
                                            const std::string& source, const Scene& scene,
                                            const NumberCompiler& number);

}  // namespace kinviz
