#pragma once
// A plot model (render/plot/plot_model.hpp) sampled from a scene: the instants of a request, the
// x quantity (time by default) and one series per y quantity, each value exactly what `eval`
// reports for that quantity at that instant (both come from QuantitySet, quantities.hpp), with
// the names, units and labels in the seed's notation that the axes and the legend print.

#include <string>
#include <vector>

#include "app/plot/plot_units.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/plot/plot_model.hpp"
#include "render/plot/plot_picture.hpp"

namespace kinviz {

/// The largest --samples of a plot (docs/limits.md).
inline constexpr int kMaxPlotSamples = 100000;

/// A request from the command line.
struct PlotRequest {
  /// Quantity names (eval --json paths), each with an optional unit suffix ":deg" or ":rad"
  /// for an angle quantity ("coordinates.theta2.q:deg").
  std::vector<std::string> y;
  std::string x = "time";
  double from = 0, to = 0;  ///< time range (from < to)
  int samples = 600;        ///< instants, evenly from `from` to `to`
  int in_frame = 0;
  bool in_given = false;
  AngleUnit angles = AngleUnit::Radian;        ///< angle quantities without a suffix (--units)
  render::PlotAxisChoice x_axis, y_axis;       ///< the author's labels and ranges
  std::string y_option = "y", x_option = "x";  ///< the options errors name (without "--")
};

/// The quantity names of an option's values, each a comma-separated list ("Q1,Q2"), in order
/// (--y of `plot`, --plot of `render`, `figure` and `view`). Throws UsageError naming
/// --`option` for an empty name.
std::vector<std::string> quantityList(const std::vector<std::string>& values,
                                      const std::string& option);

/// Evaluates the request, angle quantities in degrees where asked (q * 180 / pi, unit "°",
/// "°/s", "°/s²"). Throws UsageError ("option --y: 'points.Q.velocty.x' is not a quantity of
/// the scene (did you mean 'points.Q.velocity.x'?)") for a bad name, a unit suffix other than
/// :deg and :rad, and a unit suffix on a quantity that is not an angle.
render::PlotModel buildPlotModel(const Scene& scene, const PlotRequest& request);

/// The label markup and the unit of a quantity path (exposed for tests): "coordinates.theta1.q"
/// -> "theta_1"; ".qd" -> "thetadot_1"; "points.Q.velocity.x" -> "v_{Q,x}";
/// "frames.B.angular_velocity.z" -> "omega_{IB,z}" (with I the frame of expression); a joint
/// force "dynamics.tau.theta1" as the picture names it (jointForceMarkup of
/// kinematics/scene/figure/quantity_names.hpp: "tau_{1}") when `scene` is given.
std::string quantityMarkup(const std::string& path, const std::string& expressed_in,
                           const Scene* scene = nullptr);

}  // namespace kinviz
