#pragma once
// Construction lines: the dashed lines of a textbook construction, drawn to be legible at print
// size. An ICR construction line runs from a point of the body through the point to the
// instantaneous centre and a little past both ends, so that the lines of several points are
// seen to cross at the centre (each velocity is perpendicular to its line).

#include <Eigen/Core>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// Stroke of construction lines, pixels at scale 1 (the grid's axis lines are 1.6).
inline constexpr float kConstructionWidthPx = 1.8f;
/// Opacity of construction lines over their colour.
inline constexpr float kConstructionAlpha = 0.85f;
/// How far an ICR construction line goes past the centre and past the point, pixels at scale 1.
inline constexpr float kPastCentrePx = 26.0f;
inline constexpr float kPastPointPx = 18.0f;

/// The dashed line from a point `point` of a body through the body's instantaneous centre
/// `centre`, extended by kPastCentrePx beyond the centre and kPastPointPx beyond the point
/// (world_per_px: world units per output pixel, the print scale included). A point within a
/// pixel of the centre gives a line without points (nothing to draw).
Polyline icrConstructionLine(const Eigen::Vector3f& centre, const Eigen::Vector3f& point,
                             const Color& color, float world_per_px);

}  // namespace kinviz::render
