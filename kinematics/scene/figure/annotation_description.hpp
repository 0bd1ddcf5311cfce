#pragma once
// The scene file's `annotations:` list as written (read by scene_annotations_yaml.hpp, built by
// scene_annotations.hpp into kinematics/scene/figure/annotation.hpp). Values keep where they were
// written.

#include <optional>
#include <string>
#include <vector>

#include "kinematics/scene/figure/annotation.hpp"

namespace kinviz {

/// A scalar as written (as SourceText of scene_description.hpp): a name, a keyword or a number
/// (an expression the builder compiles).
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

}  // namespace kinviz
