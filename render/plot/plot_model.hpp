#pragma once
// What a plot shows, as numbers, before any drawing: the instants, the x quantity (time by
// default) and one series per y quantity, with the names, units and labels in the seed's
// notation that the axes and the legend print, and what the author chose for each axis (its
// label, its range). Plain data: the application fills it from the scene
// (app/plot/plot_model.hpp, each value exactly what `eval` reports), plot_picture.hpp draws it.

#include <optional>
#include <string>
#include <vector>

namespace kinviz::render {

/// One quantity on an axis.
struct PlotQuantity {
  std::string path;    ///< e.g. "coordinates.theta1.qd"
  std::string unit;    ///< e.g. "rad/s" ("°/s" when shown in degrees)
  std::string markup;  ///< label in the markup of render/text/label_markup.hpp, e.g. "thetadot_1"
  std::vector<double> values;  ///< one per instant; NaN where it does not exist
};

/// An axis's range: lo < hi, both finite, in the unit the axis shows.
struct PlotRange {
  double lo = 0, hi = 1;
};

/// What the author chose for an axis; what is not given takes the default.
struct PlotAxisChoice {
  /// The axis label in label markup instead of the quantity names with units; "" shows none.
  std::optional<std::string> label;
  /// The axis spans exactly this range (the data beyond it cut off at the frame) instead of
  /// ending at the data (x) or on the ticks that cover it (y).
  std::optional<PlotRange> range;
};

struct PlotModel {
  std::string title;  ///< the scene's title (or name)
  std::vector<double> times;
  PlotQuantity x;
  std::vector<PlotQuantity> y;
  bool x_is_time = true;
  PlotAxisChoice x_axis, y_axis;
};

}  // namespace kinviz::render
