#include "app/plot/plot_panel_request.hpp"

#include <stdexcept>
#include <utility>

#include "app/cli/args.hpp"

namespace kinviz {

namespace {

// Throws UsageError when the plot's rectangle is too small for a plot.
void checkPlotRect(const render::PanelRect& r, const PlotPanelRequest& request, float scale) {
  if (float(r.w) < 320.0f * scale || float(r.h) < 200.0f * scale)
    throw UsageError(
        "option --plot: the plot panel would be " + std::to_string(r.w) + "x" +
        std::to_string(r.h) + " pixels, expected at least 320x200 at scale 1 (a " +
        "larger --size" +
        (request.placement == render::PlotPlacement::Beside ? ", or --plot-under" : "") + ")");
}

// The size is checked before the (longer) sampling.
render::PlotModel checkedSample(const Scene& scene, const PlotPanelRequest& request, int width,
                                int height, float scale) {
  checkPlotRect(
      render::plotPanelLayout(width, height, request.placement, request.reserved_right).plot,
      request, scale);
  return PlotPanel::sample(scene, request);
}

// The plot panel of `model` in the request's layout; a rectangle too small for a plot and
// series without a finite value are errors of --plot.
render::PlotPanel laidOut(render::PlotModel model, const PlotPanelRequest& request, int width,
                          int height, float scale, render::Theme theme, bool transparent) {
  const render::PlotPanelLayout layout =
      render::plotPanelLayout(width, height, request.placement, request.reserved_right);
  checkPlotRect(layout.plot, request, scale);
  try {
    return render::PlotPanel(std::move(model), layout, width, height, scale, theme, transparent);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("option --plot: ") + e.what());
  }
}

}  // namespace

void declarePlotPanelOptions(Args& args) {
  args.option("plot",
              "a plot panel beside the picture with a cursor at its time: quantities, "
              "comma-separated or repeated (names of 'kinviz eval SCENE --csv', docs/plot.md)",
              true)
      .flag("plot-under", "put the --plot panel under the picture instead of beside it");
}

void declarePlotPanelAxisOptions(Args& args) {
  args.option("plot-x",
              "the --plot panel's x quantity (default time): a phase portrait, one angle "
              "against another");
  declarePlotAxisOptions(args, "plot-");
}

PlotPanelRequest plotPanelRequest(const Args& args) {
  PlotPanelRequest r;
  r.y = quantityList(args.all("plot"), "plot");
  if (args.has("plot-under")) {
    if (r.y.empty()) throw UsageError("option --plot-under: needs --plot QUANTITIES");
    r.placement = render::PlotPlacement::Under;
  }
  if (const auto x = args.get("plot-x")) {
    if (r.y.empty()) throw UsageError("option --plot-x: needs --plot QUANTITIES");
    r.x = *x;
  }
  r.axes = plotAxisOptions(args, "plot-");
  if (!r.axes.first_given.empty() && r.y.empty())
    throw UsageError("option --" + r.axes.first_given + ": needs --plot QUANTITIES");
  return r;
}

render::PlotModel PlotPanel::sample(const Scene& scene, const PlotPanelRequest& request) {
  PlotRequest pr;
  pr.y = request.y;
  pr.x = request.x;
  pr.from = scene.model.start_time;
  pr.to = scene.model.end_time;
  pr.samples = request.samples;
  pr.angles = request.axes.angles;
  pr.x_axis = request.axes.x;
  pr.y_axis = request.axes.y;
  pr.y_option = "plot";
  pr.x_option = "plot-x";
  return buildPlotModel(scene, pr);
}

PlotPanel::PlotPanel(const Scene& scene, const PlotPanelRequest& request, int width, int height,
                     float scale, render::Theme theme, bool transparent)
    : PlotPanel(checkedSample(scene, request, width, height, scale), request, width, height, scale,
                theme, transparent) {}

PlotPanel::PlotPanel(render::PlotModel model, const PlotPanelRequest& request, int width,
                     int height, float scale, render::Theme theme, bool transparent)
    : render::PlotPanel(
          laidOut(std::move(model), request, width, height, scale, theme, transparent)) {}

std::optional<PlotPanel> plotPanelFor(const Scene& scene, const PlotPanelRequest& request,
                                      render::ViewOptions& view) {
  if (request.y.empty()) return std::nullopt;
  std::optional<PlotPanel> plot(std::in_place, scene, request, view.width, view.height, view.scale,
                                view.theme, view.transparent);
  view.width = plot->mechanismRect().w;
  view.height = plot->mechanismRect().h;
  return plot;
}

}  // namespace kinviz
