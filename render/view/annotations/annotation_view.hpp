#pragma once
// The annotations of a figure (kinematics/scene/figure/annotation.hpp) as draw-list items, computed
// on the CPU from the evaluated Data of the instant shown: angle arcs (polyline, arrowhead arrow,
// label), right-angle marks, free text, title and caption, dimension lines, label-only points,
// ground hatching, pin supports and slider guides, in world units like every other item. Texts
// name their item (ItemRef), so the finishing pass places them as any label. Called by the
// scene view (scene_view.hpp) once the camera and the other items are known. No GL.

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/view/motion_samples.hpp"
#include "render/view/palette.hpp"

namespace kinviz::render {

/// Appends the items of every annotation of `scene` at the instant `data` to `list` (whose
/// camera, size and scale are set). `motion`: the motion samples (a slider guide spans its
/// coordinate's range over the whole motion).
void addAnnotations(DrawList& list, const kinviz::Scene& scene, const Data& data,
                    const MotionSamples& motion, const Palette& palette);

}  // namespace kinviz::render
