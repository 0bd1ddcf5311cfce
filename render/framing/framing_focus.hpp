#pragma once
// Framing a still figure on one part of the mechanism (`camera: {focus: FRAME}` in a scene
// file): the figure is fitted to what belongs to FRAME and the frames carried by it (their
// triads, points, velocities and accelerations, angular velocities, bodies, and their ICRs with
// the construction lines), as a textbook draws a vehicle and its ICR large; everything else
// (the whole path, the inertial triad, declared vectors reaching other frames, annotations) is
// drawn as usual where it falls, and the image clips it. An animation keeps the whole motion in
// view (its framing holds still over the frames). No GL.

#include <vector>

#include "kinematics/scene/scene.hpp"

namespace kinviz::render {

/// Whether frame `f` is `root` or carried by it (its descendant in the frame tree).
bool inFocus(const kinviz::Model& model, int root, int f);

/// The scene as the focused framing fits it: the same model, with show lists, bodies and
/// declared vectors kept only where they belong to `root`'s subtree (inFocus), and no traces,
/// centrodes, instant centres, screw axes, dynamics layers or annotations.
kinviz::Scene focusedScene(const kinviz::Scene& scene, int root);

}  // namespace kinviz::render
