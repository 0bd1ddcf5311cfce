#include "app/plot_panel.hpp"

#include <algorithm>
#include <cmath>

#include "app/args.hpp"
#include "render/picture.hpp"

namespace kinviz {

namespace {

// Throws UsageError when the plot's rectangle is too small for a plot.
void checkPlotRect(const render::PanelRect& r, const PlotPanelRequest& request, float scale) {
  if (float(r.w) < 320.0f * scale || float(r.h) < 200.0f * scale)
    throw UsageError("option --plot: the plot panel would be " + std::to_string(r.w) + "x" +
                     std::to_string(r.h) + " pixels, expected at least 320x200 at scale 1 (a " +
                     "larger --size" +
                     (request.placement == PlotPlacement::Beside ? ", or --plot-under" : "") + ")");
}

// The size is checked before the (longer) sampling.
PlotModel checkedSample(const Scene& scene, const PlotPanelRequest& request, int width, int height,
                        float scale) {
  checkPlotRect(plotPanelLayout(width, height, request.placement, request.reserved_right).plot,
                request, scale);
  return PlotPanel::sample(scene, request);
}

}  // namespace

void declarePlotPanelOptions(Args& args) {
  args.option("plot",
              "a plot panel beside the picture with a cursor at its time: quantities, "
              "comma-separated or repeated (names of 'kinviz eval SCENE --csv', docs/plot.md)",
              true)
      .flag("plot-under", "put the --plot panel under the picture instead of beside it");
}

PlotPanelRequest plotPanelRequest(const Args& args) {
  PlotPanelRequest r;
  r.y = quantityList(args.all("plot"), "plot");
  if (args.has("plot-under")) {
    if (r.y.empty()) throw UsageError("option --plot-under: needs --plot QUANTITIES");
    r.placement = PlotPlacement::Under;
  }
  return r;
}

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

PlotModel PlotPanel::sample(const Scene& scene, const PlotPanelRequest& request) {
  PlotRequest pr;
  pr.y = request.y;
  pr.from = scene.model.start_time;
  pr.to = scene.model.end_time;
  pr.samples = request.samples;
  try {
    return buildPlotModel(scene, pr);
  } catch (const UsageError& e) {
    // buildPlotModel names the option --y; here the quantities come from --plot.
    std::string what = e.what();
    if (what.rfind("option --y", 0) == 0) what = "option --plot" + what.substr(10);
    throw UsageError(what);
  }
}

PlotPanel::PlotPanel(const Scene& scene, const PlotPanelRequest& request, int width, int height,
                     float scale, render::Theme theme, bool transparent)
    : PlotPanel(checkedSample(scene, request, width, height, scale), request, width, height, scale,
                theme, transparent) {}

PlotPanel::PlotPanel(PlotModel model, const PlotPanelRequest& request, int width, int height,
                     float scale, render::Theme theme, bool transparent)
    : layout_(plotPanelLayout(width, height, request.placement, request.reserved_right)),
      model_(std::move(model)),
      width_(width),
      height_(height),
      scale_(scale),
      theme_(theme),
      transparent_(transparent) {
  const render::PanelRect& r = layout_.plot;
  checkPlotRect(r, request, scale);
  PlotStyle style;
  style.width = r.w;
  style.height = r.h;
  style.scale = scale;
  style.theme = theme;
  style.transparent = transparent;
  try {
    plot_ = plotDrawList(model_, style, &area_);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("option --plot: ") + e.what());
  }
  render::finishPicture(plot_);
  area_.x0 += float(r.x);
  area_.x1 += float(r.x);
  area_.y0 += float(r.y);
  area_.y1 += float(r.y);
}

std::optional<PlotPanel> plotPanelFor(const Scene& scene, const PlotPanelRequest& request,
                                      render::ViewOptions& view) {
  if (request.y.empty()) return std::nullopt;
  std::optional<PlotPanel> plot(std::in_place, scene, request, view.width, view.height, view.scale,
                                view.theme, view.transparent);
  view.width = plot->mechanismRect().w;
  view.height = plot->mechanismRect().h;
  return plot;
}

double PlotPanel::timeAt(float x) const {
  if (model_.times.empty()) return 0.0;
  const double u = double(x - area_.x0) / double(area_.x1 - area_.x0);
  const double t = area_.xlo + u * (area_.xhi - area_.xlo);
  return std::clamp(t, model_.times.front(), model_.times.back());
}

double PlotPanel::valueAt(std::size_t series, double t) const {
  const std::vector<double>& times = model_.times;
  const std::vector<double>& v = model_.y.at(series).values;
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

render::Composition PlotPanel::compose(render::DrawList mechanism, double t) const {
  const render::Palette& pal = render::palette(theme_);
  render::Composition c;
  c.width = width_;
  c.height = height_;
  c.scale = scale_;
  c.background = pal.background;
  c.transparent = transparent_;
  c.panels.push_back({layout_.mechanism, std::move(mechanism)});
  c.panels.push_back({layout_.plot, plot_});
  c.overlay = render::overlayList(width_, height_, scale_);
  render::CompositionOverlay o(c.overlay);
  if (model_.x_is_time && !model_.times.empty()) {
    const double tc = std::clamp(t, model_.times.front(), model_.times.back());
    const float x = area_.px(tc);
    render::Color cursor = pal.text;
    cursor.a = 0.55f;
    o.line({{x, area_.y0}, {x, area_.y1}}, cursor, 1.5f);
    for (std::size_t i = 0; i < model_.y.size(); ++i) {
      const double y = valueAt(i, tc);
      if (!std::isfinite(y) || y < area_.ylo || y > area_.yhi) continue;
      o.dot({x, area_.py(y)}, seriesColor(theme_, int(i)), 9.0f);
    }
  }
  render::finishComposition(c);
  return c;
}

}  // namespace kinviz
