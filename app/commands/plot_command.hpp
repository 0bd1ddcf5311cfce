#pragma once
// `kinviz plot SCENE -o FILE.png|.svg|.pdf --y QUANTITIES [--x QUANTITY] [--from T --to T]
// [--samples N]`: time series or phase portraits of the quantities `eval` reports
// (docs/plot.md), drawn by the figure backends.

#include <string>
#include <vector>

#include "app/cli/args.hpp"

namespace kinviz {

/// Returns the exit status (0 ok, 1 runtime failure, 2 bad input).
int runPlot(const std::vector<std::string>& words);
/// The options of `kinviz plot`, declared (not parsed).
Args plotArgs();
/// The command on parsed options (not --help); throws UsageError, SceneError and IoError, and
/// prints its "wrote" line only when `report`.
int plotFromArgs(const Args& args, bool report);

}  // namespace kinviz
