#pragma once
// `kinviz render`, `kinviz figure` and the main job (`kinviz` with no arguments).

#include <string>
#include <vector>

namespace kinviz {

/// Each returns the exit status (0 ok, 1 runtime failure, 2 bad input).
int runRender(const std::vector<std::string>& words);
int runFigure(const std::vector<std::string>& words);
/// Renders the default example to out/NAME/ (PNG frames and NAME.mp4).
int runMainJob();

}  // namespace kinviz
