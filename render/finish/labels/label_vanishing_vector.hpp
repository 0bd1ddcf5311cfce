#pragma once
// A vector that has (nearly) vanished on screen is drawn without its label. A quadrotor
// settling into a hover has a v_C of a pixel or two, hidden under the body; its label, with no
// room beside that speck, sat 35 px off at the end of a leader line that read as the arrow
// itself. A textbook draws no v_C for a body at rest and names no arrow too short to see as one.
// So a velocity, acceleration or angular one shorter on screen than kUnlabelledVectorPx loses
// its label; in an animation (LabelHistory) it gets it back from kRelabelledVectorPx on, so a
// length hovering about the threshold does not make the label blink. Frame axes keep theirs
// (frame_axis_letters.hpp decides those). No GL.

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// Pixels at scale 1: shorter than this, a vector is not labelled (about its head's length) ...
inline constexpr float kUnlabelledVectorPx = 8.0f;
/// ... and once unlabelled in an animation, labelled again only from this length on.
inline constexpr float kRelabelledVectorPx = 12.0f;

/// Whether the label of `arrow` (drawn as `screen`) is left out. scale: the picture's scale;
/// unlabelled_before: its label was left out in the previous frame of the animation.
bool vectorTooShortToLabel(const Arrow& arrow, const ScreenArrow& screen, float scale,
                           bool unlabelled_before);

}  // namespace kinviz::render
