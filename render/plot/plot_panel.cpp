#include "render/plot/plot_panel.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "render/finish/picture.hpp"

namespace kinviz::render {

PlotPanelLayout plotPanelLayout(int width, int height, PlotPlacement placement,
                                int reserved_right) {
  PlotPanelLayout l;
  width = std::max(0, width - reserved_right);
  if (placement == PlotPlacement::Beside) {
    const int w = int(std::lround(float(width) * kMechanismShareBeside));
    l.mechanism = {0, 0, w, height};
    l.plot = {w, 0, width - w, height};
  } else {
    const int h = int(std::lround(float(height) * kMechanismShareUnder));
    l.mechanism = {0, 0, width, h};
    l.plot = {0, h, width, height - h};
  }
  return l;
}

PlotPanel::PlotPanel(PlotModel model, const PlotPanelLayout& layout, int width, int height,
                     float scale, Theme theme, bool transparent)
    : layout_(layout),
      model_(std::move(model)),
      width_(width),
      height_(height),
      scale_(scale),
      theme_(theme),
      transparent_(transparent) {
  const PanelRect& r = layout_.plot;
  PlotStyle style;
  style.width = r.w;
  style.height = r.h;
  style.scale = scale;
  style.theme = theme;
  style.transparent = transparent;
  plot_ = plotDrawList(model_, style, &area_);
  finishPicture(plot_);
  area_.x0 += float(r.x);
  area_.x1 += float(r.x);
  area_.y0 += float(r.y);
  area_.y1 += float(r.y);
}

double PlotPanel::timeAt(float x) const {
  if (model_.times.empty()) return 0.0;
  const double u = double(x - area_.x0) / double(area_.x1 - area_.x0);
  const double t = area_.xlo + u * (area_.xhi - area_.xlo);
  return std::clamp(t, model_.times.front(), model_.times.back());
}

namespace {

// values (one per time of `times`, increasing) at t: linear between the samples, exactly the
// sample at a sample time, the first or last value outside.
double interpolate(const std::vector<double>& times, const std::vector<double>& v, double t) {
  if (times.empty()) return NAN;
  if (t <= times.front()) return v.front();
  if (t >= times.back()) return v.back();
  const std::size_t k =
      std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  const double t0 = times[k - 1], t1 = times[k];
  if (t == t0) return v[k - 1];
  const double u = (t - t0) / (t1 - t0);
  return v[k - 1] + u * (v[k] - v[k - 1]);
}

}  // namespace

double PlotPanel::valueAt(std::size_t series, double t) const {
  return interpolate(model_.times, model_.y.at(series).values, t);
}

double PlotPanel::xAt(double t) const {
  if (model_.x_is_time && !model_.times.empty())
    return std::clamp(t, model_.times.front(), model_.times.back());
  return interpolate(model_.times, model_.x.values, t);
}

std::optional<Eigen::Vector2f> PlotPanel::dotAt(std::size_t series, double t) const {
  if (model_.times.empty()) return std::nullopt;
  const double tc = std::clamp(t, model_.times.front(), model_.times.back());
  const double x = xAt(tc), y = valueAt(series, tc);
  if (!std::isfinite(x) || !std::isfinite(y) || x < area_.xlo || x > area_.xhi || y < area_.ylo ||
      y > area_.yhi)
    return std::nullopt;
  return Eigen::Vector2f(area_.px(x), area_.py(y));
}

Composition PlotPanel::compose(DrawList mechanism, double t) const {
  const Palette& pal = palette(theme_);
  Composition c;
  c.width = width_;
  c.height = height_;
  c.scale = scale_;
  c.background = pal.background;
  c.transparent = transparent_;
  c.panels.push_back({layout_.mechanism, std::move(mechanism)});
  c.panels.push_back({layout_.plot, plot_});
  c.overlay = overlayList(width_, height_, scale_);
  CompositionOverlay o(c.overlay);
  // Against time a line across the area at t; against another quantity (a phase portrait)
  // only the dots, each where its curve is at t.
  const double tc = model_.x_is_time ? xAt(t) : NAN;
  if (tc >= area_.xlo && tc <= area_.xhi) {
    const float x = area_.px(tc);
    Color cursor = pal.text;
    cursor.a = 0.55f;
    o.line({{x, area_.y0}, {x, area_.y1}}, cursor, 1.5f);
  }
  for (std::size_t i = 0; i < model_.y.size(); ++i)
    if (const auto dot = dotAt(i, t)) o.dot(*dot, seriesColor(theme_, int(i)), 9.0f);
  finishComposition(c);
  return c;
}

}  // namespace kinviz::render
