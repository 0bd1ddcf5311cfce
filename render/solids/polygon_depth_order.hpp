#pragma once
// Back-to-front order of planar convex polygons for a painter's algorithm, exact also where
// solids cross each other: a BSP tree (binary space partitioning) of the polygons' planes,
// splitting a polygon that crosses a plane, walked from the side away from the eye. The faces
// of one convex solid need no tree among themselves (WorldPolygon::group). Used by the vector
// backend instead of a depth buffer. No GL.

#include <cstddef>
#include <vector>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// A planar convex polygon in world coordinates; `tag` says what it belongs to (pieces of a
/// split polygon keep it).
struct WorldPolygon {
  std::vector<Eigen::Vector3f> points;
  std::size_t tag = 0;
  /// Optional, one per edge (points[i] -> points[i + 1]): whether the edge is inside a
  /// surface (shared with a neighbouring face, or made by a cut) rather than on its outline.
  /// Cutting keeps the flags and marks the new edges inner.
  std::vector<char> inner_edge = {};
  /// Polygons of one group may be drawn among themselves by `layer` alone, lower first,
  /// whatever the eye: the faces of one convex solid that face the eye (they never overlap)
  /// over the back faces of its outline hull (always behind them). A list of one group is a
  /// leaf of the tree, so a lone solid costs no cuts and no deep tree.
  std::size_t group = 0;
  int layer = 0;
};

/// The polygons (or pieces of them) in an order in which each is drawn after every one that
/// it hides part of, seen from `camera`. Polygons with fewer than 3 points or no area are
/// dropped.
std::vector<WorldPolygon> depthOrder(std::vector<WorldPolygon> polygons, const Camera& camera);

}  // namespace kinviz::render
