#pragma once
// The plot beside the animation (`render --plot`, `figure --plot`): one composition
// (render/composition.hpp) of the mechanism's picture and a plot panel of quantities over the
// scene's time span, with a cursor at the picture's time: a vertical line across the plot area
// and a dot on each series. The plot is sampled once (buildPlotModel, the same evaluation as
// `eval`) and its draw list finished once; each frame only places the mechanism's list and
// draws the cursor in the composition's overlay. No GL.

#include <optional>
#include <string>
#include <vector>

#include "app/args.hpp"
#include "app/plot_model.hpp"
#include "app/plot_picture.hpp"
#include "render/composition.hpp"
#include "render/scene_view.hpp"

namespace kinviz {

/// Where the plot goes: beside the mechanism (to its right) or under it.
enum class PlotPlacement { Beside, Under };

/// Fraction of the output the mechanism keeps (of the width beside, of the height under).
inline constexpr float kMechanismShareBeside = 0.56f;
inline constexpr float kMechanismShareUnder = 0.62f;

/// The mechanism's and the plot's rectangles in a width x height output.
struct PlotPanelLayout {
  render::PanelRect mechanism, plot;
};
/// `reserved_right` columns at the right edge are left to neither (the viewer's control panel).
PlotPanelLayout plotPanelLayout(int width, int height, PlotPlacement placement,
                                int reserved_right = 0);

/// What a plot panel shows and how.
struct PlotPanelRequest {
  std::vector<std::string> y;  ///< quantity names (eval --csv columns)
  PlotPlacement placement = PlotPlacement::Beside;
  int samples = 600;  ///< instants over the scene's time span
  /// Columns at the output's right edge that the mechanism and the plot leave free (the
  /// viewer's control panel covers them); 0 for files.
  int reserved_right = 0;
};

/// Declares --plot and --plot-under (render, figure and view).
void declarePlotPanelOptions(Args& args);
/// The request of --plot Q1,Q2 (repeatable) and --plot-under; empty y without --plot. Throws
/// UsageError for an empty name or --plot-under without --plot.
PlotPanelRequest plotPanelRequest(const Args& args);

class PlotPanel {
 public:
  /// Samples the quantities over the scene's time span and lays out the plot for an output of
  /// width x height pixels at `scale` in `theme`. Throws UsageError for a bad quantity name and
  /// when the plot's rectangle is smaller than 320 x 200 pixels at scale 1.
  PlotPanel(const Scene& scene, const PlotPanelRequest& request, int width, int height, float scale,
            render::Theme theme, bool transparent);
  /// The same from series sampled before (sample()): a new layout without a new evaluation
  /// (the viewer's window was resized).
  PlotPanel(PlotModel model, const PlotPanelRequest& request, int width, int height, float scale,
            render::Theme theme, bool transparent);

  /// The series of a request over the scene's time span (the evaluation of `eval`). Throws
  /// UsageError naming --plot for a bad quantity name.
  static PlotModel sample(const Scene& scene, const PlotPanelRequest& request);

  /// The size of the mechanism's picture (its ViewOptions width and height).
  const render::PanelRect& mechanismRect() const { return layout_.mechanism; }
  const render::PanelRect& plotRect() const { return layout_.plot; }
  const PlotModel& model() const { return model_; }
  /// The plot area in output pixels (the plot panel's area moved to its rectangle).
  const PlotArea& area() const { return area_; }

  /// The composition of the instant t: `mechanism` (finished, of mechanismRect()'s size), the
  /// plot, and the cursor at t (clamped to the plotted times) in the overlay, finished.
  render::Composition compose(render::DrawList mechanism, double t) const;

  /// The time under output column x (continuous pixels, as area()): the inverse of the
  /// cursor's placement, clamped to the plotted times. Only for plots against time.
  double timeAt(float x) const;

  /// The value of series `series` at t, linear between the samples (NaN where the series has
  /// none); at a sample time, exactly the sample.
  double valueAt(std::size_t series, double t) const;

 private:
  PlotPanelLayout layout_;
  PlotModel model_;
  PlotArea area_;
  render::DrawList plot_;  ///< finished
  int width_, height_;
  float scale_;
  render::Theme theme_;
  bool transparent_;
};

/// The plot panel of `request` for an output of view's size (nullopt when request.y is empty),
/// with `view` shrunk to the mechanism's rectangle: the set-up `render --plot` and
/// `figure --plot` share. Throws as the PlotPanel constructor does.
std::optional<PlotPanel> plotPanelFor(const Scene& scene, const PlotPanelRequest& request,
                                      render::ViewOptions& view);

}  // namespace kinviz
