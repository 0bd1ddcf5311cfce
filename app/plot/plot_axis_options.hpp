#pragma once
// The options that shape a plot's axes, on the command line: --units (angles in degrees or
// radians), --xlabel and --ylabel (label markup instead of the quantity names with units),
// --xrange and --yrange (an axis that spans exactly A to B) of `kinviz plot`, and the same with
// the prefix "plot-" (--plot-units, --plot-xlabel, ...) for the plot panel of `render` and
// `figure`. Bad values are usage errors naming the option.

#include <string>

#include "app/cli/args.hpp"
#include "app/plot/plot_units.hpp"
#include "render/plot/plot_model.hpp"

namespace kinviz {

/// What the options ask of the axes.
struct PlotAxisOptions {
  AngleUnit angles = AngleUnit::Radian;  ///< --units: angle quantities without a unit suffix
  render::PlotAxisChoice x, y;           ///< --xlabel, --xrange; --ylabel, --yrange
  /// The first of them given on the command line ("" for none), e.g. "plot-xrange".
  std::string first_given;
};

/// Declares --PREFIXunits, --PREFIXxlabel, --PREFIXylabel, --PREFIXxrange, --PREFIXyrange.
void declarePlotAxisOptions(Args& args, const std::string& prefix);

/// The values of the options declared with `prefix` (absent options keep the defaults). Throws
/// UsageError naming the option for a unit other than deg and rad, label markup with an open
/// group or quote, and a range that is not A:B with A < B.
PlotAxisOptions plotAxisOptions(const Args& args, const std::string& prefix);

/// "A:B" as a range: each end a decimal number ("-0.5", "1e3") or a multiple of pi ("pi",
/// "-pi", "2pi", "pi/2", "-3pi/2", "1.5pi": k * pi / n), A < B. Throws UsageError naming
/// --`option` otherwise.
render::PlotRange parsePlotRange(const std::string& text, const std::string& option);

}  // namespace kinviz
