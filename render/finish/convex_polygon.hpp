#pragma once
// Convex polygons in pixels (x right, y down seen as a plain xy plane): the hull of points, the
// area of a box a polygon covers, whether a box meets one, the distance between them and the
// polygon grown by a margin. The shapes label placement and its measurement test against
// (labels/label_ink.hpp), and a solid's footprint (screen_geometry.hpp). No GL.

#include <Eigen/Core>
#include <vector>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// The convex hull of `points` (counter-clockwise in x right / y down pixels seen as a plain
/// xy plane; collinear points dropped); fewer than 3 points come back as they are.
std::vector<Eigen::Vector2f> convexHull(std::vector<Eigen::Vector2f> points);

/// The area of `box` covered by the convex polygon `hull`.
float coveredArea(const Box2& box, const std::vector<Eigen::Vector2f>& hull);

/// Whether the closed box and the closed convex polygon (any orientation; 1 or 2 points: a
/// point or a segment) share a point: the separating axis test.
bool boxMeetsPolygon(const Box2& box, const std::vector<Eigen::Vector2f>& polygon);

/// The distance from `box` to the convex polygon (0 when they meet).
float boxToPolygon(const Box2& box, const std::vector<Eigen::Vector2f>& polygon);

/// The convex polygon grown by `margin` pixels all round (a superset of the Minkowski sum with
/// the disc of that radius: each vertex pushed out in eight directions, by margin / cos 22.5°).
std::vector<Eigen::Vector2f> grownPolygon(const std::vector<Eigen::Vector2f>& polygon,
                                          float margin);

/// The thick segment a-b of half width `half_width`, its ends squared off half_width beyond a
/// and b (a superset of the round-capped stroke), as a convex polygon.
std::vector<Eigen::Vector2f> thickSegment(const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                                          float half_width);

/// The disc as a convex polygon around it (a regular 12-gon whose sides touch the circle).
std::vector<Eigen::Vector2f> discPolygon(const Eigen::Vector2f& centre, float radius);

/// The smallest box holding every point.
Box2 boundsOf(const std::vector<Eigen::Vector2f>& points);

}  // namespace kinviz::render
