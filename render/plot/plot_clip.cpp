#include "render/plot/plot_clip.hpp"

#include <cassert>
#include <cmath>
#include <utility>

namespace kinviz::render {

namespace {

// Liang-Barsky: the parameters [t0, t1] of the part of p + t (q - p), t in [0, 1], inside r;
// false when no part is inside.
bool clipSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const DataRect& r, double& t0,
                 double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Eigen::Vector2d d = q - p;
  const double ps[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double qs[4] = {p.x() - r.xlo, r.xhi - p.x(), p.y() - r.ylo, r.yhi - p.y()};
  for (int k = 0; k < 4; ++k) {
    if (ps[k] == 0.0) {
      if (qs[k] < 0.0) return false;
      continue;
    }
    const double t = qs[k] / ps[k];
    if (ps[k] < 0.0) {
      if (t > t1) return false;
      if (t > t0) t0 = t;
    } else {
      if (t < t0) return false;
      if (t < t1) t1 = t;
    }
  }
  return true;
}

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> clipSeries(const std::vector<double>& x,
                                                     const std::vector<double>& y,
                                                     const DataRect& rect) {
  assert(x.size() == y.size() && "clipSeries: one x per y");
  // The rectangle widened by 1e-9 of its sides: rounding in the covering ticks cuts nothing.
  const double ex = 1e-9 * (rect.xhi - rect.xlo), ey = 1e-9 * (rect.yhi - rect.ylo);
  const DataRect r{rect.xlo - ex, rect.xhi + ex, rect.ylo - ey, rect.yhi + ey};
  const auto inside = [&](const Eigen::Vector2d& p) {
    return p.x() >= r.xlo && p.x() <= r.xhi && p.y() >= r.ylo && p.y() <= r.yhi;
  };
  std::vector<std::vector<Eigen::Vector2d>> runs;
  std::vector<Eigen::Vector2d> run;
  const auto flush = [&] {
    if (run.size() >= 2) runs.push_back(std::move(run));
    run.clear();
  };
  bool have_prev = false;
  Eigen::Vector2d prev;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Eigen::Vector2d p(x[k], y[k]);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      flush();
      have_prev = false;
      continue;
    }
    if (!have_prev) {
      if (inside(p)) run.push_back(p);
    } else {
      double t0 = 0, t1 = 1;
      if (!clipSegment(prev, p, r, t0, t1)) {
        flush();
      } else {
        if (t0 > 0.0 || run.empty()) {
          // Entering the rectangle (or starting on its edge).
          flush();
          run.push_back(t0 > 0.0 ? Eigen::Vector2d(prev + t0 * (p - prev)) : prev);
        }
        if (t1 < 1.0) {
          run.push_back(prev + t1 * (p - prev));
          flush();
        } else {
          run.push_back(p);
        }
      }
    }
    prev = p;
    have_prev = true;
  }
  flush();
  return runs;
}

}  // namespace kinviz::render
