#pragma once
// Scrubbing in the viewer's plot panel: a left press in the plot's rectangle sets the time to
// the time under the pointer (PlotPanel::timeAt, the inverse of the cursor's placement) and
// pauses playback; while the button stays down the time follows the pointer's x, also past
// the plot's edges (clamped to the plotted times). Reads the current ImGui mouse input; the
// control panel keeps the mouse it wants.

#include "app/plot/plot_panel_request.hpp"
#include "app/viewer/side_panel.hpp"

namespace kinviz {

/// Whether a scrub is in progress (carried from frame to frame).
struct PlotScrub {
  bool active = false;
};

struct ScrubResult {
  bool time = false;  ///< state.time changed
  /// The plot owns this frame's mouse (a scrub, or the pointer over the plot with no button
  /// held): the camera must not orbit, pan or zoom from it.
  bool mouse = false;
};

/// One frame of scrubbing (between ImGui::NewFrame and ImGui::Render, after the panel).
ScrubResult scrubPlot(const PlotPanel& plot, PlotScrub& scrub, SidePanelState& state);

}  // namespace kinviz
