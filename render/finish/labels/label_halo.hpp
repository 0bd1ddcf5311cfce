#pragma once
// The halo of a label: what keeps text legible where it crosses lines.
//
// On an opaque background the halo is the background's colour (the theme's halo colour: white
// on the light theme, the dark grey of the dark theme), kHaloPerSize of the text size wide: it
// cuts the lines under the text and cannot be seen elsewhere. A transparent picture is laid on
// a background nobody knows (a coloured slide, a page), where a wide halo in the theme's colour
// would be a sticker around every label. There the halo is a thin outline, kThinHaloPerSize of
// the text size (about a pixel at label size), in the theme's halo colour, which is the
// contrast of the text colour: it still separates the text from lines under it, and hugs the
// glyphs too closely to show as a patch on any background. A label that lies wholly on a body
// gets a halo of the body's colour instead, and a colour that stands out from it
// (label_surface.hpp).

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// Halo width over text size on an opaque background, and on a transparent one.
inline constexpr float kHaloPerSize = 0.12f;
inline constexpr float kThinHaloPerSize = 0.05f;
/// Opacity of the thin outline on a transparent picture (at most the theme's).
inline constexpr float kThinHaloAlpha = 0.8f;

struct LabelHalo {
  float px = 0;  ///< 0: no halo
  Color color{};
};

/// The halo of `text` drawn at size_px output pixels on `list` (its transparent flag decides).
LabelHalo labelHalo(const Text& text, const DrawList& list, float size_px);

}  // namespace kinviz::render
