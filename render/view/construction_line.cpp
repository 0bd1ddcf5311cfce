#include "render/view/construction_line.hpp"

#include <cmath>

namespace kinviz::render {

Polyline icrConstructionLine(const Eigen::Vector3f& centre, const Eigen::Vector3f& point,
                             const Color& color, float world_per_px) {
  Polyline ray;
  const Eigen::Vector3f d = point - centre;
  const float len = d.norm();
  // A point at the centre (a wheel's contact point) has no line of its own.
  if (!(len > world_per_px) || !std::isfinite(len)) return ray;
  const Eigen::Vector3f u = d / len;
  ray.points = {centre - u * (kPastCentrePx * world_per_px),
                point + u * (kPastPointPx * world_per_px)};
  ray.color = color;
  ray.color.a = kConstructionAlpha;
  ray.width_px = kConstructionWidthPx;
  ray.dashed = true;
  ray.dash_px = 8.0f;
  return ray;
}

}  // namespace kinviz::render
