#pragma once
// The ground grid gives way under text: where a grid line would run through a finished label
// (the legend's words, a title, a frame's name), the line is cut for the label's ink box plus a
// small gap. A halo only covers the glyphs' outlines, so without this a grid line shows between
// the words and the letters of a legend entry and reads as strike-through.
//
// Under world labels only polylines marked backdrop (the grid) are cut. Under the picture's own
// text (screen-space labels: the legend, a title, a caption) every line gives way: a trace, an
// ICR construction line or a centrode that runs off behind the legend would otherwise show as
// a stray stroke between its words. Arrows, markers and solids stay as drawn.

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// Cuts the backdrop polylines of `list.finished` around every finished label's ink box grown
/// by `gap_px` (output pixels), and every polyline around the screen-space labels' boxes. Keeps
/// depth and distance along the line of the remaining pieces.
void cutBackdropUnderLabels(DrawList& list, float gap_px);

/// The parts of the segment a -> b outside the box, as parameter intervals [t0, t1] of
/// a + t (b - a) in [0, 1], in order (0, 1 or 2 of them). Exposed for tests.
std::vector<std::pair<float, float>> outsideBox(const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                                                const Box2& box);

}  // namespace kinviz::render
