#include "render/view/trace_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kinviz::render {

Eigen::Vector3d cubicHermite(const TraceState& a, const TraceState& b, double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * a.r + (s3 - 2 * s2 + s) * h * a.v + (3 * s2 - 2 * s3) * b.r +
         (s3 - s2) * h * b.v;
}

Eigen::Vector3d quinticHermite(const TraceState& a, const TraceState& b, double h, double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  const double h0 = 1 - 10 * s3 + 15 * s4 - 6 * s5;
  const double h1 = s - 6 * s3 + 8 * s4 - 3 * s5;
  const double h2 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5);
  const double h3 = 0.5 * (s3 - 2 * s4 + s5);
  const double h4 = -4 * s3 + 7 * s4 - 3 * s5;
  const double h5 = 10 * s3 - 15 * s4 + 6 * s5;
  return h0 * a.r + h1 * h * a.v + h2 * h * h * a.a + h3 * h * h * b.a + h4 * h * b.v + h5 * b.r;
}

double cubicError(const TraceState& a, const TraceState& b, double h) {
  double e = 0;
  for (const double s : {0.25, 0.5, 0.75})
    e = std::max(e, (cubicHermite(a, b, h, s) - quinticHermite(a, b, h, s)).norm());
  return e;
}

int refinementPieces(const TraceState& a, const TraceState& b, double h, double tolerance) {
  const double error = cubicError(a, b, h) / tolerance;
  double turn = 0;
  // The turn of the velocity over a chord that is not negligible (at a cusp the direction
  // flips over a vanishing chord).
  const double va = a.v.norm(), vb = b.v.norm();
  if ((b.r - a.r).norm() > tolerance && va > 0 && vb > 0) {
    const double c = std::clamp(a.v.dot(b.v) / (va * vb), -1.0, 1.0);
    turn = std::acos(c) * 180.0 / std::numbers::pi / kTraceMaxTurnDeg;
  }
  if (!(error > 1) && !(turn > 1)) return 1;
  // Not finite (a state that is not): as many as allowed.
  const double pieces = std::max(std::ceil(std::sqrt(std::sqrt(error))), std::ceil(turn));
  return std::isfinite(pieces) ? int(std::clamp(pieces, 2.0, double(kTraceMaxPieces)))
                               : kTraceMaxPieces;
}

void refineTraces(TraceSampling& sampling, double tolerance, const TraceEvaluator& at) {
  if (!(tolerance > 0)) return;
  for (int pass = 0; pass < kTraceRefinePasses; ++pass) {
    struct Wanted {
      std::size_t interval;
      int pieces;
    };
    std::vector<Wanted> wanted;
    std::size_t added = 0;
    for (std::size_t k = 0; k + 1 < sampling.times.size(); ++k) {
      const double h = sampling.times[k + 1] - sampling.times[k];
      int pieces = 1;
      for (std::size_t i = 0; i < sampling.states[k].size(); ++i)
        pieces = std::max(pieces, refinementPieces(sampling.states[k][i], sampling.states[k + 1][i],
                                                   h, tolerance));
      if (pieces > 1) {
        wanted.push_back({k, pieces});
        added += std::size_t(pieces - 1);
      }
    }
    if (wanted.empty()) return;
    const std::size_t room =
        kMaxTraceSamples > sampling.times.size() ? kMaxTraceSamples - sampling.times.size() : 0;
    if (added > room) {
      // The neediest first, as far as the room goes.
      std::stable_sort(wanted.begin(), wanted.end(),
                       [](const Wanted& x, const Wanted& y) { return x.pieces > y.pieces; });
      std::size_t used = 0, kept = 0;
      for (; kept < wanted.size() && used + std::size_t(wanted[kept].pieces - 1) <= room; ++kept)
        used += std::size_t(wanted[kept].pieces - 1);
      wanted.resize(kept);
      std::sort(wanted.begin(), wanted.end(),
                [](const Wanted& x, const Wanted& y) { return x.interval < y.interval; });
      added = used;
    }
    if (wanted.empty()) return;
    TraceSampling next;
    next.times.reserve(sampling.times.size() + added);
    next.states.reserve(sampling.times.size() + added);
    std::size_t w = 0;
    for (std::size_t k = 0; k < sampling.times.size(); ++k) {
      next.times.push_back(sampling.times[k]);
      next.states.push_back(std::move(sampling.states[k]));
      if (w < wanted.size() && wanted[w].interval == k) {
        const double t0 = sampling.times[k], t1 = sampling.times[k + 1];
        for (int j = 1; j < wanted[w].pieces; ++j) {
          const double t = t0 + (t1 - t0) * double(j) / double(wanted[w].pieces);
          next.times.push_back(t);
          next.states.push_back(at(t));
        }
        ++w;
      }
    }
    sampling = std::move(next);
  }
}

}  // namespace kinviz::render
