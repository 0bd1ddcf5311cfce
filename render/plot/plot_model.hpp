#pragma once
// What a plot shows, as numbers, before any drawing: the instants, the x quantity (time by
// default) and one series per y quantity, with the names, units and labels in the seed's
// notation that the axes and the legend print. Plain data: the application fills it from the
// scene (app/plot/plot_model.hpp, each value exactly what `eval` reports), plot_picture.hpp
// draws it.

#include <string>
#include <vector>

namespace kinviz::render {

/// One quantity on an axis.
struct PlotQuantity {
  std::string path;    ///< e.g. "coordinates.theta1.qd"
  std::string unit;    ///< e.g. "rad/s"
  std::string markup;  ///< label in the markup of render/text/label_markup.hpp, e.g. "thetadot_1"
  std::vector<double> values;  ///< one per instant; NaN where it does not exist
};

struct PlotModel {
  std::string title;  ///< the scene's title (or name)
  std::vector<double> times;
  PlotQuantity x;
  std::vector<PlotQuantity> y;
  bool x_is_time = true;
};

}  // namespace kinviz::render
