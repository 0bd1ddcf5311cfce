#pragma once
// What a draw list draws, as framing items (framing.hpp): a world point and the pixel box it
// covers around its projection, for every item of the list and every label after layout.
//   arrows     the corners of their outline (shaft and heads, with the outline ring), each
//              relative to the nearer end of the arrow
//   markers    the disc, ring or cross with its strokes and outline
//   polylines  every point with the half width of the stroke (backdrop lines left out)
//   solids     points on their silhouette (box corners, rim circles, sphere extremes) with
//              the outline's width
//   labels     the anchor with the laid-out ink box and halo at the label's offset
// Screen-space texts (the legend) are placed by the picture itself and are left out. The
// list's camera gives the screen directions of arrows and the silhouettes of round solids;
// these hardly change with the framing (not at all in an orthographic view), so framing from
// a list built with a first guess of the camera is exact after a second pass. No GL.

#include <map>
#include <string>
#include <vector>

#include "render/draw_list/draw_list.hpp"
#include "render/framing/framing.hpp"
#include "render/text/font.hpp"

namespace kinviz::render {

/// Points on the outline of a solid as `camera` sees it (world): a box's corners, the rim
/// circles of cylinders and cones (24 points each) and a cone's apex, the extremes of spheres
/// and of a capsule's end spheres across the view. Their projections' box is the solid's
/// (within 1 - cos 7.5 deg of a rim's radius).
std::vector<Eigen::Vector3f> silhouettePoints(const Mesh& mesh, const Camera& camera);

/// Collects the framing items of one or more draw lists (a whole motion's worth of them).
/// Label layouts are remembered by their text and size, so each text is laid out once.
class FramingCollector {
 public:
  /// fonts: for the labels' text boxes; null leaves labels out.
  explicit FramingCollector(const FontSet* fonts) : fonts_(fonts) {}
  /// Appends the items of `list` (unfinished: its items in world units and _px sizes).
  void add(const DrawList& list);
  const std::vector<FramingItem>& items() const { return items_; }

 private:
  const FontSet* fonts_;
  std::map<std::string, Box2> label_boxes_;  ///< ink box with halo, origin-relative
  std::vector<FramingItem> items_;
};

}  // namespace kinviz::render
