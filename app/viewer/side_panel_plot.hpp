#pragma once
// The viewer panel's Plot tab: show or hide the plot panel beside (or under) the picture and
// choose its quantities (a text field of names, and a list of the scene's coordinates and
// points to add from). Only ImGui:: calls on SidePanelState::plot; the viewer samples and lays out
// the plot (render/plot/plot_panel.hpp) when this says it changed.

#include "app/viewer/side_panel.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {

/// Draws the tab's widgets (inside the tab item); returns true when the plot choice changed
/// (shown, placement, or quantities confirmed with Enter or added from the list).
bool drawPlotTab(const Scene& scene, SidePanelState& state);

/// Copies state.plot.quantities into the text field (after the quantities changed elsewhere).
void syncPlotField(PlotChoice& plot);

}  // namespace kinviz
