#pragma once
// The plot beside the animation: one composition (render/compose/composition.hpp) of the
// mechanism's picture and a plot panel of quantities over the scene's time span, against time
// or against another quantity (a phase portrait, the rocker's angle against the crank's), with
// a cursor at the picture's time: a dot on each series where it is at that time and, against
// time, a vertical line across the plot area. The
// plot's draw list is made and finished once; each frame only places the mechanism's list and
// draws the cursor in the composition's overlay. No GL.

#include <cstddef>
#include <optional>

#include <Eigen/Core>

#include "render/compose/composition.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/plot/plot_model.hpp"
#include "render/plot/plot_picture.hpp"
#include "render/view/view_options.hpp"

namespace kinviz::render {

/// Where the plot goes: beside the mechanism (to its right) or under it.
enum class PlotPlacement { Beside, Under };

/// Fraction of the output the mechanism keeps (of the width beside, of the height under).
inline constexpr float kMechanismShareBeside = 0.56f;
inline constexpr float kMechanismShareUnder = 0.62f;

/// The mechanism's and the plot's rectangles in a width x height output.
struct PlotPanelLayout {
  PanelRect mechanism, plot;
};
/// `reserved_right` columns at the right edge are left to neither (the viewer's control panel).
PlotPanelLayout plotPanelLayout(int width, int height, PlotPlacement placement,
                                int reserved_right = 0);

class PlotPanel {
 public:
  /// Lays out the plot of `model` in layout.plot of a width x height output at `scale` in
  /// `theme`, its draw list finished. Throws std::invalid_argument when no series has a finite
  /// value (plotDrawList).
  PlotPanel(PlotModel model, const PlotPanelLayout& layout, int width, int height, float scale,
            Theme theme, bool transparent);

  /// The size of the mechanism's picture (its ViewOptions width and height).
  const PanelRect& mechanismRect() const { return layout_.mechanism; }
  const PanelRect& plotRect() const { return layout_.plot; }
  const PlotModel& model() const { return model_; }
  /// The plot area in output pixels (the plot panel's area moved to its rectangle).
  const PlotArea& area() const { return area_; }

  /// The composition of the instant t: `mechanism` (finished, of mechanismRect()'s size), the
  /// plot, and the cursor at t (clamped to the plotted times) in the overlay, finished: the
  /// dots of dotAt() and, against time, a line across the area at t.
  Composition compose(DrawList mechanism, double t) const;

  /// The time under output column x (continuous pixels, as area()): the inverse of the
  /// cursor's placement, clamped to the plotted times. Only for plots against time.
  double timeAt(float x) const;

  /// The value of series `series` at t, linear between the samples (NaN where the series has
  /// none); at a sample time, exactly the sample.
  double valueAt(std::size_t series, double t) const;
  /// The x quantity at t, as valueAt; against time, t clamped to the plotted times.
  double xAt(double t) const;
  /// The cursor's dot of series `series` at t (clamped to the plotted times) in output pixels:
  /// (xAt, valueAt) on the axes; nullopt where the series has no value or the point lies
  /// outside the axes' ranges.
  std::optional<Eigen::Vector2f> dotAt(std::size_t series, double t) const;

 private:
  PlotPanelLayout layout_;
  PlotModel model_;
  PlotArea area_;
  DrawList plot_;  ///< finished
  int width_, height_;
  float scale_;
  Theme theme_;
  bool transparent_;
};

}  // namespace kinviz::render
