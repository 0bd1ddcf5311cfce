#pragma once
// The scene file's `annotations:` list (docs/scene-format.md, "Annotations"): each entry a
// mapping with a `type` (angle, right_angle, text, title, caption, dimension, point_label,
// ground, pin, slider_guide) and the keys of that type. The reader checks only the structure
// (which keys, scalars or lists) into AnnotationDescriptions; the builder resolves the names of
// points, frames, vectors and coordinates, parses directions (`F1.x`, `-I.y`, a vector's name,
// `v(P)`, `a(P)`, a line `[P, Q]`) and places (a point, a frame's origin, `[x, y, z]` in I),
// compiles the numbers and checks what each type needs, into Scene::annotations
// (figure/annotation.hpp). Errors are SceneError at their place, unknown names with a "did you
// mean".

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/figure/annotation.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {

class YamlReader;

/// The top-level key of the annotations list.
inline constexpr const char* kAnnotationsKey = "annotations";

// ---------------------------------------------------------------------------------------------
// As written
// ---------------------------------------------------------------------------------------------

/// A scalar as written (as SourceText of scene_values.hpp): a name, a keyword or a number (an
/// expression the builder compiles).
struct AnnotationScalar {
  std::string text;
  SourceLocation at;
  bool quoted = false;  ///< written in quotes: the text starts one column after `at`
};

/// A reference as written: one scalar (a name such as `P`, `F1.x`, `top_left`, a number) or a
/// list of scalars (`[x, y, z]` numbers, `[P, Q]` point names).
struct AnnotationRef {
  std::vector<AnnotationScalar> items;
  bool list = false;
  SourceLocation at;
};

/// One entry of `annotations:`. The keys each type accepts are checked by the reader.
struct AnnotationDescription {
  AnnotationType type = AnnotationType::Text;
  SourceLocation at;
  std::optional<AnnotationRef> from, to, place, image, offset, coordinate, frame, point;
  std::optional<AnnotationScalar> label, size, units, side, towards;  ///< size: a number
  std::optional<bool> arrow, reference, value, hatched;
};

// ---------------------------------------------------------------------------------------------
// Reading and building
// ---------------------------------------------------------------------------------------------

/// Reads root["annotations"] (if present) into `out`.
void readAnnotations(const YAML::Node& root, std::vector<AnnotationDescription>& out,
                     const YamlReader& r);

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
