#pragma once
// The scene file's `styles:` as read (scene_style_yaml.hpp): each styled element by its kind
// and name, where it was written, and its checked values; names are resolved by the builder.

#include <string>
#include <vector>

#include "kinematics/multibody/model.hpp"
#include "kinematics/scene/figure/element_style.hpp"

namespace kinviz {

/// One element's style as written.
struct StyleEntryDescription {
  std::string kind;   ///< frames, points, vectors, traces, bodies
  std::string name;   ///< the element's name
  SourceLocation at;  ///< of the name
  ElementStyle style;
};

struct StylesDescription {
  std::vector<StyleEntryDescription> entries;
  GhostStyle ghost;
};

}  // namespace kinviz
