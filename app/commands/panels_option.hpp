#pragma once
// `kinviz figure SCENE --panels TIMES [--columns N]`: a figure of panels without `panels:` in
// the scene, for the stroboscopic sequence a lecturer shows of a mechanism. One panel per
// instant of TIMES (A:B:STEP or T1,T2,..., as `eval --times`), each the scene's own picture at
// that instant (its triads, layers and annotations, one framing for all, so lengths compare),
// captioned with its time "t = 0.5 s" (as many decimals as the instants need, at most 3), in
// rows of at most 4 panels unless --columns says otherwise. The panels replace a scene's own
// `panels:`; drawn by panels_figure.hpp.

#include <optional>
#include <string>

#include "kinematics/scene/scene.hpp"

namespace kinviz {

/// The help line of --panels.
inline constexpr const char* kPanelsHelp =
    "a figure of panels, one per instant (A:B:STEP or T1,T2,...), captioned with its time";

/// Most panels in a row of `figure --panels` without --columns.
inline constexpr int kPanelsPerRow = 4;

/// The panels of `--panels text` for `scene`, in rows of `columns` (none: at most
/// kPanelsPerRow, rows as even as can be). Throws UsageError "option --panels: ..." for a list
/// that is not instants, more than kMaxPanels of them or an instant outside the scene's time
/// span, and "option --columns: ..." for columns outside 1..kMaxPanels.
ScenePanels panelsAtTimes(const Scene& scene, const std::string& text, std::optional<int> columns);

class Args;

/// What --panels and --columns of `figure` make of `scene`: with --panels its panels replaced by
/// panelsAtTimes (not with --time or --times); with --columns alone the panels of its own
/// `panels:` in rows of that many. Throws UsageError naming the option.
void applyPanelsOptions(const Args& args, Scene& scene);

/// The fewest decimals, at most 3, that write every one of `times` exactly (0.5 and 1: 1).
int timeDecimals(const std::vector<double>& times);

}  // namespace kinviz
