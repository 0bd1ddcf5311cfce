#pragma once
// Ghosts that read the same on every theme. A ghost (a stroboscope's earlier instant, a body or
// frame in the ghost style, any translucent body) is its colour drawn at an opacity over the
// background: on the light theme's white a dark-blue link at 0.3 is a clear pale blue, on the
// dark theme's near-black the same opacity leaves a shade barely off the background. The
// opacity is chosen per background so that the ghost's lightness contrast with it (CIE L*, of
// the colour blended over the background as the backends blend) is the one it has over white,
// the reference the scene's opacities are written for. Over white it is the opacity unchanged.
// A body's colour counts as the mesh shader lights its face toward the eye (shading darkens
// it, which is what makes a dark theme's ghost vanish).

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// The most opaque a ghost gets (it stays lighter than the solid it repeats).
inline constexpr float kMaxGhostOpacity = 0.8f;

/// CIE L* (0 black .. 100 white) of an sRGB colour; alpha is ignored.
float lightness(const Color& color);

/// The opacity of a ghost of colour `color` over `background` (opaque) whose lightness
/// contrast with the background is the one `alpha` gives it over white: alpha itself over
/// white and for opaque colours (alpha >= 1), at most max(alpha, kMaxGhostOpacity).
float ghostOpacity(const Color& color, float alpha, const Color& background);

/// The opacity of the translucent mesh `mesh` of `list` over the list's background: its colour
/// lit as the mesh shader lights a face toward the eye, its alpha made a ghost's (above).
float ghostMeshOpacity(const DrawList& list, const Mesh& mesh);

}  // namespace kinviz::render
