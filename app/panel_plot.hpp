#pragma once
// The viewer panel's Plot tab: show or hide the plot panel beside (or under) the picture and
// choose its quantities (a text field of names, and a list of the scene's coordinates and
// points to add from). Only ImGui:: calls on PanelState::plot; the viewer samples and lays out
// the plot (app/plot_panel.hpp) when this says it changed.

#include "app/panel.hpp"
#include "kinematics/scene.hpp"

namespace kinviz {

/// Draws the tab's widgets (inside the tab item); returns true when the plot choice changed
/// (shown, placement, or quantities confirmed with Enter or added from the list).
bool drawPlotTab(const Scene& scene, PanelState& state);

/// Copies state.plot.quantities into the text field (after the quantities changed elsewhere).
void syncPlotField(PlotChoice& plot);

}  // namespace kinviz
