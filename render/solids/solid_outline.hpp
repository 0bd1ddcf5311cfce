#pragma once
// The outline of a solid: the dark silhouette ring that keeps a planar figure crisp. It is the
// solid's colour darkened, dark ink as on a printed page; but on a dark slide a solid that is
// itself dark (a black wheel, a dark grey base) would lose its edge against the background, so
// there the outline is light instead. Both backends (gl_solid_pass.cpp, solid_polygons.cpp)
// take their outline colour from here. No GL.

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// Relative luminance of a colour (Rec. 709 weights on its components), in [0, 1].
float luminance(const Color& c);

/// The outline colour of a solid of colour `body` on `background`: `body` darkened to 30%,
/// or, when that would not stand out from a dark background (a dark solid on a dark slide), a
/// light tint of `body`. Alpha is the body's.
Color solidOutlineColor(const Color& body, const Color& background);

}  // namespace kinviz::render
