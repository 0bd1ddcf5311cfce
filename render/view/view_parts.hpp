#pragma once
// Internal to the scene view (scene_view.hpp): the text sizes and line widths its items share,
// and the small helpers every kind of item uses (colours, labels, the names of points and
// frames).

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "kinematics/multibody/model.hpp"
#include "kinematics/scene/figure/label_overrides.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/view/palette.hpp"

namespace kinviz::render {

/// Text sizes and line widths in pixels at scale 1.
inline constexpr float kLabelPx = 21.0f;
inline constexpr float kSmallPx = 16.0f;
inline constexpr float kArrowWidthPx = 3.4f;
inline constexpr float kArrowHeadPx = 15.0f;
inline constexpr float kAxisWidthPx = 2.6f;
inline constexpr float kAxisHeadPx = 11.0f;

/// The colour of a 0xRRGGBB hex value with alpha `a`.
Color rgb(int hex, float a = 1.0f);

/// A world vector in the draw list's single precision.
Eigen::Vector3f f3(const Eigen::Vector3d& v);

/// A label of `spans` at `anchor`, moved by `offset` pixels, in `color` with the palette's halo.
Text label(const std::vector<TextSpan>& spans, const Eigen::Vector3f& anchor,
           const Eigen::Vector2f& offset, const Color& color, const Palette& pal,
           float size = kLabelPx, Align align = Align::Center);

/// The spans of a quantity's symbol `name` subscripted by the names of points or frames
/// (namedSymbol of label_markup.hpp: v with P₁ for the point "P_1").
std::vector<TextSpan> symbol(const std::string& name, const std::vector<std::string>& names,
                             bool bold = true);

/// An item's label: the one the scene sets for `key` in `labels` (`labels:` of the scene file,
/// no spans for `false`) or else `generated`.
std::vector<TextSpan> itemLabel(const std::map<int, LabelOverride>& labels, int key,
                                std::vector<TextSpan> generated);

/// How far out an arrow's label sits, as a fraction of its full offset: 1 for arrows longer
/// than 24 px (at scale 1), less for shorter ones, 0 for none, so that the label moves
/// continuously when the arrow turns through zero length.
float shortArrowReach(float length_px, float scale);

/// Makes the last label added to `list` name the item (kind, index).
void names(DrawList& list, ItemKind kind, std::size_t index);

/// The name a point is shown by: its label, or its name when it has none.
const std::string& pointName(const Model& m, int p);
/// The name a frame is shown by: its label, or its name when it has none.
const std::string& frameName(const Model& m, int f);
/// The name a body counts by among the instant centres: frame I (the ground) is body "1",
/// others their frameName (so I with subscript 13 for the frame "3" or "link3").
std::string bodyName(const Model& m, int f);

}  // namespace kinviz::render
