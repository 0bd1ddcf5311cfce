#pragma once
// The scene file's `styles:` mapping (docs/scene-format.md, "Styles"):
//
//   styles:
//     frames:  {B: {color: teal, triad: single, width: 2, dash: [6, 4], opacity: 0.8}, ...}
//     points:  {P: {color: "#c62828"}}
//     vectors: {r_OP: {color: black, width: 2, dash: [8, 4]}}
//     traces:  {Q: {color: teal, width: 3, opacity: 0.6, tail: 2}}
//     bodies:  {crank: {color: orange, opacity: 0.5, ghost: true}}
//     ghost:   {opacity: 0.3, dash: [5, 4], color: grey, times: true}
//
// readStyles checks the structure and the values (a colour name or '#rrggbb' or [r, g, b(, a)],
// a width >= 0, opacity in [0, 1], a dash list of positive numbers) and buildStyles resolves
// the names against the built scene; every error is a SceneError at the offending node.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "kinematics/multibody/model.hpp"
#include "kinematics/scene/figure/element_style.hpp"

namespace kinviz {

class YamlReader;
struct Scene;

/// The top-level key of the styles mapping.
inline constexpr const char* kStylesKey = "styles";

/// One element's style as written.
struct StyleEntryDescription {
  std::string kind;   ///< frames, points, vectors, traces, bodies
  std::string name;   ///< the element's name
  SourceLocation at;  ///< of the name
  ElementStyle style;
};

/// The styles as read: each styled element by its kind and name, where it was written, and its
/// checked values; names are resolved by buildStyles.
struct StylesDescription {
  std::vector<StyleEntryDescription> entries;
  GhostStyle ghost;
  /// ghost label: a coordinate's name, where it was written (resolved by buildStyles).
  std::string ghost_label;
  SourceLocation ghost_label_at;
};

/// Reads root["styles"] (if present) into `out`.
void readStyles(const YAML::Node& root, StylesDescription& out, const YamlReader& r);

/// Resolves the names of `d` into scene.styles; call once frames, points, vectors and bodies
/// are built. An unknown name is a SceneError at its place with a "did you mean".
void buildStyles(const StylesDescription& d, const std::string& source, Scene& scene);

}  // namespace kinviz
