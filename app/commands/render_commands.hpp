#pragma once
// `kinviz render`, `kinviz figure` and the main job (`kinviz` with no arguments).

#include <string>
#include <vector>

#include "app/cli/args.hpp"

namespace kinviz {

/// Each returns the exit status (0 ok, 1 runtime failure, 2 bad input).
int runRender(const std::vector<std::string>& words);
int runFigure(const std::vector<std::string>& words);
/// The options of `kinviz render` and `kinviz figure`, declared (not parsed).
Args renderArgs();
Args figureArgs();
/// The commands on parsed options (not --help): what runRender and runFigure do after parsing.
/// They throw UsageError, SceneError and IoError instead of printing them; figure prints its
/// "wrote" line only when `report` (render prints nothing with --quiet).
int renderFromArgs(const Args& args);
int figureFromArgs(const Args& args, bool report);
/// Renders the default example to out/NAME/ (PNG frames and NAME.mp4).
int runMainJob();

}  // namespace kinviz
