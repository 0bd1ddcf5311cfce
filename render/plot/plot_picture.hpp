#pragma once
// A plot model (plot_model.hpp) -> a draw list: the frame of the axes (a time axis spans exactly
// the plotted times; other axes end on ticks), grid lines at the ticks
// (plot_ticks.hpp), tick labels, axis labels with units, a title, a legend above the axes (so
// it never covers the data) and one line per series, all in output pixels on the CPU. The
// backends that draw figures draw it: the GL renderer (PNG) and the cairo vector backend
// (SVG, PDF). Lines are world-space polylines under an orthographic camera that maps one
// world unit to one output pixel; texts are screen-space labels without halos.

#include "render/draw_list/draw_list.hpp"
#include "render/plot/plot_model.hpp"
#include "render/view/palette.hpp"

namespace kinviz::render {

/// The height of a plot's axis labels and legend at scale 1, in pixels (ticks are 16).
inline constexpr float kPlotLabelPx = 18.0f;

struct PlotStyle {
  int width = 1200;  ///< output pixels (scale applied)
  int height = 750;
  float scale = 1.0f;  ///< text sizes and line widths multiply by it
  Theme theme = Theme::Light;
  bool transparent = false;
};

/// The plot area in output pixels (exposed for tests and the cursor of a plot panel).
struct PlotArea {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;       ///< left, top, right, bottom
  double xlo = 0, xhi = 1, ylo = 0, yhi = 1;  ///< axis ranges (first and last tick)
  float px(double x) const { return float(x0 + (x - xlo) / (xhi - xlo) * (x1 - x0)); }
  float py(double y) const { return float(y1 - (y - ylo) / (yhi - ylo) * (y1 - y0)); }
};

/// The draw list of a plot; `area` (if given) receives the plot area. Throws
/// std::invalid_argument when no series has a finite value.
DrawList plotDrawList(const PlotModel& model, const PlotStyle& style, PlotArea* area = nullptr);

/// Colour of series k in a theme.
Color seriesColor(Theme theme, int k);

}  // namespace kinviz::render
