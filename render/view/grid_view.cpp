// The ground grid of a scene view (SceneView::addGrid): lines at a "nice" step over the
// visible picture of a planar figure seen orthographically, else around and under the whole
// motion; the axes x = 0 and y = 0 stronger.

#include "render/view/scene_view.hpp"

#include <algorithm>
#include <cmath>

#include "render/plot/nice_numbers.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz::render {

namespace {

// The lines of the grid in each direction: about 15 at a nice step; more only in roundoff.
constexpr double kMaxGridLines = 200;

}  // namespace

void SceneView::addGrid(DrawList& list) const {
  const Palette& pal = palette(options_.theme);
  const bool planar = scene_.show.planar;
  Eigen::Vector2d lo, hi;
  double z = 0.0;
  if (planar && camera_.projection == Projection::Orthographic) {
    const double hh = camera_.half_height, hw = hh * double(list.width) / double(list.height);
    lo = Eigen::Vector2d(camera_.target.x() - hw, camera_.target.y() - hh);
    hi = Eigen::Vector2d(camera_.target.x() + hw, camera_.target.y() + hh);
    z = motion_.bounds.min().z() - 0.05 * motion_.characteristic;
  } else {
    const Eigen::Vector3d c = motion_.bounds.center();
    const double r =
        0.65 * motion_.bounds.diagonal().head<2>().maxCoeff() + 0.25 * motion_.characteristic;
    // Under the whole motion, so no body dips through the ground grid.
    z = std::min(0.0, motion_.bounds.min().z()) - 0.01 * motion_.characteristic;
    lo = Eigen::Vector2d(c.x() - r, c.y() - r);
    hi = Eigen::Vector2d(c.x() + r, c.y() + r);
  }
  const double step = niceStep((hi - lo).maxCoeff() / 14.0);
  const auto line = [&](Eigen::Vector3d a, Eigen::Vector3d b, bool axis) {
    Polyline l;
    l.points = {f3(a), f3(b)};
    l.color = axis ? pal.grid_axis : pal.grid;
    l.width_px = axis ? 1.6f : 1.0f;
    l.backdrop = true;
    list.polylines.push_back(l);
  };
  // Lines counted by an int, never by adding the step: far from the origin (a mechanism at
  // 1e15) the step is below a double's spacing there, and x += step (or ++k for the line's
  // number k = x / step, past 2^53) would never end.
  const auto lines = [&](double from, double to, const auto& draw) {
    if (!(step > 0) || !std::isfinite(from) || !std::isfinite(to)) return;
    const double first = std::ceil(from / step), last = std::floor(to / step);
    if (!(last - first < kMaxGridLines)) return;
    for (int i = 0; i <= int(last - first); ++i) draw((first + i) * step, first + i == 0);
  };
  lines(lo.x(), hi.x(), [&](double x, bool axis) { line({x, lo.y(), z}, {x, hi.y(), z}, axis); });
  lines(lo.y(), hi.y(), [&](double y, bool axis) { line({lo.x(), y, z}, {hi.x(), y, z}, axis); });
}

}  // namespace kinviz::render
