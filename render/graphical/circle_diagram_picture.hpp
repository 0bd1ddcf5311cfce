#pragma once
// The circle diagram of Kennedy's construction (kinematics/graphical/kennedy_construction.hpp),
// for a panel beside the mechanism: the links as points on a circle, numbered as the instant
// centres name them (the ground 1), and each instant centre known as the chord between its two
// links: the primary centres (pins, sliders, rolling contacts) as solid chords, each secondary
// centre as a chord in the centres' colour labelled with its step, the two triangles that close
// on it (the Kennedy lines it was found from) shaded for the last step of a partial diagram. A draw
// list in the panel's pixels (the composition overlay's camera), finished like any other.

#include "kinematics/graphical/kennedy_construction.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/graphical/polygon_picture.hpp"

namespace kinviz::render {

/// The circle diagram of `k`, fitted into the panel; the secondary centres up to step `steps`
/// (all when negative; 0: the primary centres alone).
DrawList circleDiagramPicture(const Scene& scene, const KennedyConstruction& k,
                              const PolygonPictureStyle& style, int steps = -1);

}  // namespace kinviz::render
