#include "render/finish/backdrop_gaps.hpp"

#include <algorithm>

namespace kinviz::render {

std::vector<std::pair<float, float>> outsideBox(const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                                                const Box2& box) {
  // Liang-Barsky: the part inside is [t_in, t_out]; the rest is outside.
  float t_in = 0.0f, t_out = 1.0f;
  const Eigen::Vector2f d = b - a;
  const float p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const float q[4] = {a.x() - box.x0, box.x1 - a.x(), a.y() - box.y0, box.y1 - a.y()};
  bool misses = false;
  for (int i = 0; i < 4 && !misses; ++i) {
    if (p[i] == 0.0f) {
      misses = q[i] < 0.0f;  // parallel to this side and outside it
    } else {
      const float r = q[i] / p[i];
      if (p[i] < 0.0f)
        t_in = std::max(t_in, r);
      else
        t_out = std::min(t_out, r);
    }
  }
  if (misses || !(t_in < t_out)) return {{0.0f, 1.0f}};
  std::vector<std::pair<float, float>> out;
  if (t_in > 0.0f) out.push_back({0.0f, t_in});
  if (t_out < 1.0f) out.push_back({t_out, 1.0f});
  return out;
}

namespace {

// One run cut by one box: the pieces of the run outside it.
std::vector<ScreenPolyline::Run> cutRun(const ScreenPolyline::Run& run, const Box2& box) {
  std::vector<ScreenPolyline::Run> pieces;
  ScreenPolyline::Run current;
  const auto lerp = [&](std::size_t j, float t, ScreenPolyline::Run& into) {
    into.px.push_back(run.px[j] + t * (run.px[j + 1] - run.px[j]));
    into.depth.push_back(run.depth[j] + t * (run.depth[j + 1] - run.depth[j]));
    into.along.push_back(run.along[j] + t * (run.along[j + 1] - run.along[j]));
  };
  const auto flush = [&] {
    if (current.px.size() >= 2) pieces.push_back(std::move(current));
    current = {};
  };
  for (std::size_t j = 0; j + 1 < run.px.size(); ++j) {
    for (const auto& [t0, t1] : outsideBox(run.px[j], run.px[j + 1], box)) {
      if (t0 > 0.0f || current.px.empty()) {
        flush();
        lerp(j, t0, current);
      }
      lerp(j, t1, current);
      if (t1 < 1.0f) flush();
    }
  }
  flush();
  return pieces;
}

}  // namespace

void cutBackdropUnderLabels(DrawList& list, float gap_px) {
  FinishedPicture& f = list.finished;
  for (std::size_t k = 0; k < f.polylines.size() && k < list.polylines.size(); ++k) {
    const bool backdrop = list.polylines[k].backdrop;
    ScreenPolyline& line = f.polylines[k];
    const float grow = gap_px + line.half_width;
    for (const FinishedLabel& label : f.labels) {
      // The grid under every label; any line under the picture's own text (legend, title).
      if (label.glyphs.empty() || !(backdrop || label.screen_space)) continue;
      const Box2 box{label.ink.x0 - grow, label.ink.y0 - grow, label.ink.x1 + grow,
                     label.ink.y1 + grow};
      std::vector<ScreenPolyline::Run> runs;
      for (const ScreenPolyline::Run& run : line.runs) {
        if (run.px.size() < 2) continue;
        for (ScreenPolyline::Run& piece : cutRun(run, box)) runs.push_back(std::move(piece));
      }
      line.runs = std::move(runs);
    }
  }
}

}  // namespace kinviz::render
