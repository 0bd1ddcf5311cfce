#pragma once
// Spots beside the item a label names, all round it: the shifts that put a label's box next to
// the point its item is at (a marker's centre, an arrow's head or middle), at a small gap, in
// each of a set of directions. Label placement (label_placement.hpp) tries them as well as its
// rings of shifts around the label's preferred spot: in a crowd of arrows at one joint the
// free pocket is often just the other side of the point (above it when below is taken), which
// the rings reach only farther off, with a leader line. No GL.

#include <Eigen/Core>
#include <vector>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// Where the item a label names is, in pixels: the point the label is anchored at and how far
/// round it the item's ink reaches there (a marker's radius, half an arrow head).
struct ItemAnchor {
  Eigen::Vector2f px{0, 0};
  float radius = 0;
};

/// The shift of `box` that puts it in direction `dir` (a unit vector) from anchor.px, its
/// nearest point `gap` pixels off the disc (anchor.px, anchor.radius).
Eigen::Vector2f besideShift(const Box2& box, const ItemAnchor& anchor, const Eigen::Vector2f& dir,
                            float gap);

/// besideShift for every direction in `dirs` and every gap in `gaps`, gaps outer, directions
/// inner, in the order given.
std::vector<Eigen::Vector2f> besideShifts(const Box2& box, const ItemAnchor& anchor,
                                          const std::vector<Eigen::Vector2f>& dirs,
                                          const std::vector<float>& gaps);

}  // namespace kinviz::render
