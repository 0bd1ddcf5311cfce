#pragma once
// What a finished picture inks, as the labels must see it: every drawn item as convex pieces in
// output pixels, each naming the item it belongs to. A label must cover none of them, its own
// item's included (a label across its own arrow hides the arrow it names). Label placement
// (label_placement.hpp) keeps off them and label_census.hpp counts the labels that do not.
//   arrows     the shaft and each head, with the outline ring round them
//   polylines  every segment of the stroke with its anti-aliased edge: construction lines,
//              traces (but the first fifth of a fading trace, nearly transparent), annotations,
//              torque arcs, centrodes; of the ground grid only its axes (the grid's wider lines;
//              the grid itself gives way under labels, backdrop_gaps.hpp)
//   markers    the disc or ring with its strokes and outline (an ICR's cross to 1.3 radii)
//   solids     the outline as drawn (the hull of the silhouette points, framing_items.hpp): its
//              edge is ink; what lies inside is a face, which a label may lie on (its halo and
//              colour suit it, label_surface.hpp) when no clear spot is near: a soft piece
// Labels and leader lines are not here: they are placed together (label_placement.hpp). No GL.

#include <Eigen/Core>
#include <vector>

#include "render/draw_list/draw_list.hpp"
#include "render/finish/screen_geometry.hpp"

namespace kinviz::render {

/// One convex piece of ink in output pixels: `polygon`, which holds the points within `grow`
/// of the convex `core` (a point, a segment or a polygon): the polygon for whether a box meets
/// the piece, the core and grow for how far a box is from it.
struct InkPiece {
  std::vector<Eigen::Vector2f> polygon;  ///< convex, at least three points
  Box2 bounds;                           ///< of the polygon
  ItemRef item;                          ///< the item it is part of
  bool soft = false;                     ///< a solid's face: labels prefer not to lie on it
  std::vector<Eigen::Vector2f> core;     ///< one to any number of points
  float grow = 0;
};

/// The distance from `box` to the piece (0 when they meet; from its core less its grow, which
/// is within 8% of the grow of the distance to its polygon).
float boxToInk(const Box2& box, const InkPiece& piece);

/// The ink of every drawn item of `list` (its items projected: list.finished, without labels).
std::vector<InkPiece> pictureInk(const DrawList& list, const Projector& p);

/// Whether `box` meets the piece (the closed box and the polygon share a point).
bool boxMeetsInk(const Box2& box, const InkPiece& piece);

}  // namespace kinviz::render
