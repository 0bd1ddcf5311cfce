#pragma once
// `kinviz figure` of a scene with `panels:` (kinematics/scene/scene_panels.hpp): one composition
// (render/compose/composition.hpp) of the panels in a grid, each the scene's picture at its own
// time with its own triads, faded "ghost" triads, layers, camera orbit and caption, the arrows from
// one panel to the next with their labels, and the title. All panels share one framing (the
// camera of the whole figure, with each panel's own orbit), so sizes compare across panels.
// No GL.

#include "kinematics/scene/scene.hpp"
#include "render/compose/composition.hpp"
#include "render/view/view_options.hpp"

namespace kinviz {

/// A panel's size without --size, in pixels at scale 1.
inline constexpr int kPanelWidthPx = 480;
inline constexpr int kPanelHeightPx = 420;
/// A fitted panel (fittedPanelsSize): the margin above and below its content, and its least
/// height, in pixels at scale 1.
inline constexpr float kFittedMarginPx = 24.0f;
inline constexpr float kMinFittedHeightPx = 120.0f;
/// Beyond this many pixels a side the figure is too large to draw (the caller says so): not
/// measured.
inline constexpr int kMaxFittedSidePx = 8192;
/// Opacity of the ghost triads.
inline constexpr float kGhostOpacity = 0.35f;

/// The output size of scene.panels with panels of kPanelWidthPx x kPanelHeightPx at `scale`.
std::pair<int, int> scenePanelsSize(const Scene& scene, float scale);

/// The output size of scene.panels (not empty) at view.scale whose panels are kPanelWidthPx
/// wide and only as high as the content of the panels needs (everything drawn, the grid aside,
/// plus a margin), at most kPanelHeightPx: a sequence of a flat mechanism becomes a strip, not
/// a row of boxes with empty bands above and below. Draws the panels once to measure them.
std::pair<int, int> fittedPanelsSize(const Scene& scene, const render::ViewOptions& view);

/// The finished composition of scene.panels (not empty) in view.width x view.height, with the
/// view options of the figure (theme, scale, layers, orbit, zoom) for every panel. Throws
/// SceneError at a panel's `hide` entry for an unknown layer, std::invalid_argument when the
/// panels do not fit into the size.
render::Composition scenePanelsComposition(const Scene& scene, const render::ViewOptions& view);

}  // namespace kinviz
