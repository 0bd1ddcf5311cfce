#pragma once
// Two draw lists of one camera as one: the items of `under` go before those of the list (drawn
// first, so under the list's own items of the same kind), each label still naming its own item.
// And fading: every item's and label's opacity multiplied by a factor (a "previous" frame drawn
// faded beside the current one). Both on draw lists in world units, before the finishing pass.
// No GL.

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// Puts the meshes, polylines, arrows, markers and texts of `under` before those of `list`
/// (the list keeps its size, camera, light and background); Text::names of both stay right.
void mergeUnder(DrawList& list, DrawList under);

/// Multiplies the alpha of every mesh, polyline, arrow, marker and text colour (and text halo)
/// by `opacity` in [0, 1].
void fade(DrawList& list, float opacity);

}  // namespace kinviz::render
