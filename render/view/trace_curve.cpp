#include "render/view/trace_curve.hpp"

#include <algorithm>
#include <cmath>

namespace kinviz::render {
namespace {

// The cubic Hermite curve of one interval and its time derivative at s in [0, 1].
TraceKnot hermiteAt(const TraceKnot& a, const TraceKnot& b, double s) {
  const float h = float(b.t - a.t), u = float(s), u2 = u * u, u3 = u2 * u;
  TraceKnot k;
  k.t = a.t + (b.t - a.t) * s;
  k.r = (2 * u3 - 3 * u2 + 1) * a.r + (u3 - 2 * u2 + u) * h * a.v + (3 * u2 - 2 * u3) * b.r +
        (u3 - u2) * h * b.v;
  const Eigen::Vector3f dr = (6 * u2 - 6 * u) * a.r + (3 * u2 - 4 * u + 1) * h * a.v +
                             (6 * u - 6 * u2) * b.r + (3 * u2 - 2 * u) * h * b.v;
  k.v = h > 0 ? Eigen::Vector3f(dr / h) : a.v;
  return k;
}

}  // namespace

int hermiteChords(const TraceKnot& a, const TraceKnot& b, float tolerance) {
  const float h = float(b.t - a.t);
  const Eigen::Vector3f b0 = a.r, b1 = a.r + a.v * (h / 3), b2 = b.r - b.v * (h / 3), b3 = b.r;
  const float m = std::max((b0 - 2 * b1 + b2).norm(), (b1 - 2 * b2 + b3).norm());
  if (!(tolerance > 0) || !std::isfinite(m)) return 1;
  const float n = std::ceil(std::sqrt(0.75f * m / tolerance));
  return std::clamp(int(std::min(n, 1e6f)), 1, kMaxChordsPerTraceInterval);
}

std::vector<Eigen::Vector3f> traceCurve(const std::vector<double>& times,
                                        const std::vector<Eigen::Vector3f>& r,
                                        const std::vector<Eigen::Vector3f>& v, double from,
                                        double to, float tolerance,
                                        const std::optional<TraceKnot>& end) {
  std::vector<Eigen::Vector3f> out;
  const std::size_t n = std::min({times.size(), r.size(), v.size()});
  if (n < 2 || !(to > from)) return out;
  from = std::max(from, times.front());
  to = end ? end->t : std::min(to, times[n - 1]);
  if (!(to > from)) return out;
  const auto knot = [&](std::size_t k) { return TraceKnot{times[k], r[k], v[k]}; };
  // The knots: the cut at `from`, the samples between, the cut (or `end`) at `to`.
  const auto at = [&](double t) {
    const std::size_t k = std::size_t(
        std::upper_bound(times.begin(), times.begin() + std::ptrdiff_t(n), t) - times.begin());
    const std::size_t i = std::clamp<std::size_t>(k, 1, n - 1) - 1;
    const double h = times[i + 1] - times[i];
    return hermiteAt(knot(i), knot(i + 1), h > 0 ? std::clamp((t - times[i]) / h, 0.0, 1.0) : 0.0);
  };
  std::vector<TraceKnot> knots{at(from)};
  for (std::size_t k = 0; k < n; ++k)
    if (times[k] > from && times[k] < to) knots.push_back(knot(k));
  knots.push_back(end ? *end : at(to));
  out.push_back(knots.front().r);
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    const int chords = hermiteChords(knots[k], knots[k + 1], tolerance);
    for (int c = 1; c <= chords; ++c)
      out.push_back(c == chords ? knots[k + 1].r
                                : hermiteAt(knots[k], knots[k + 1], double(c) / chords).r);
  }
  return out;
}

}  // namespace kinviz::render
