#pragma once
// A plot panel asked for on the command line (`render --plot`, `figure --plot`, `view --plot`):
// the options --plot and --plot-under (and, for `render` and `figure`, --plot-x and the axes'
// options of plot_axis_options.hpp with the prefix "plot-"), the request they make, and the
// plot panel of
// render/plot/plot_panel.hpp with its series sampled from the scene (buildPlotModel, the same
// evaluation as `eval`) and its errors reported as errors of the option --plot.

#include <optional>
#include <string>
#include <vector>

#include "app/cli/args.hpp"
#include "app/plot/plot_axis_options.hpp"
#include "app/plot/plot_model.hpp"
#include "render/plot/plot_panel.hpp"
#include "render/view/view_options.hpp"

namespace kinviz {

/// What a plot panel shows and how.
struct PlotPanelRequest {
  std::vector<std::string> y;  ///< quantity names (eval --csv columns), ":deg" suffixes allowed
  std::string x = "time";      ///< --plot-x: the x quantity (a phase portrait against another)
  PlotAxisOptions axes;        ///< --plot-units, --plot-xlabel, ... (plot_axis_options.hpp)
  render::PlotPlacement placement = render::PlotPlacement::Beside;
  int samples = 600;  ///< instants over the scene's time span
  /// Columns at the output's right edge that the mechanism and the plot leave free (the
  /// viewer's control panel covers them); 0 for files.
  int reserved_right = 0;
};

/// Declares --plot and --plot-under (render, figure and view).
void declarePlotPanelOptions(Args& args);
/// Declares --plot-x and --plot-units, --plot-xlabel, --plot-ylabel, --plot-xrange,
/// --plot-yrange (render and figure).
void declarePlotPanelAxisOptions(Args& args);
/// The request of --plot Q1,Q2 (repeatable), --plot-under and the options of
/// declarePlotPanelAxisOptions when declared; empty y without --plot. Throws UsageError for an
/// empty name, a bad axis option, and --plot-under or an axis option without --plot.
PlotPanelRequest plotPanelRequest(const Args& args);

/// The plot panel of a request: render::PlotPanel in the request's layout, its series sampled
/// from the scene, its errors reported as errors of --plot.
class PlotPanel : public render::PlotPanel {
 public:
  /// Samples the quantities over the scene's time span and lays out the plot for an output of
  /// width x height pixels at `scale` in `theme`. Throws UsageError for a bad quantity name and
  /// when the plot's rectangle is smaller than 320 x 200 pixels at scale 1.
  PlotPanel(const Scene& scene, const PlotPanelRequest& request, int width, int height, float scale,
            render::Theme theme, bool transparent);
  /// The same from series sampled before (sample()): a new layout without a new evaluation
  /// (the viewer's window was resized).
  PlotPanel(render::PlotModel model, const PlotPanelRequest& request, int width, int height,
            float scale, render::Theme theme, bool transparent);

  /// The series of a request over the scene's time span (the evaluation of `eval`). Throws
  /// UsageError naming --plot (--plot-x) for a bad quantity name or unit suffix.
  static render::PlotModel sample(const Scene& scene, const PlotPanelRequest& request);
};

/// The plot panel of `request` for an output of view's size (nullopt when request.y is empty),
/// with `view` shrunk to the mechanism's rectangle: the set-up `render --plot` and
/// `figure --plot` share. Throws as the PlotPanel constructor does.
std::optional<PlotPanel> plotPanelFor(const Scene& scene, const PlotPanelRequest& request,
                                      render::ViewOptions& view);

}  // namespace kinviz
