#pragma once
// The scene's `labels:` applied to a scene view's draw list (kinematics/scene/figure/
// label_overrides.hpp): each text whose item key the scene lists is re-worded, left out
// (`false`), put on a side of its anchor and moved by the offset. A side replaces the offset the
// view generated; an offset alone moves the generated spot. Placement then keeps a sided label
// on its side (render/finish/labels/label_placement.hpp). No GL.

#include "kinematics/scene/figure/label_overrides.hpp"
#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

void applyLabelOverrides(DrawList& list, const SceneLabels& labels);

}  // namespace kinviz::render
