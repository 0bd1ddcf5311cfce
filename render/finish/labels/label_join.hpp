#pragma once
// One label for coinciding axes. Frames that share an origin and an axis (an Euler sequence
// after its first rotation about z: z_I and z_B′; every frame of a rotating frame at t = 0)
// draw their arrows on top of each other; two labels at one tip would stack there. A textbook
// writes one label, "z_I = z_B′", and so does the picture: the axes' labels whose drawn arrows
// coincide become one label, the texts in list order joined by " = ", at the first one's
// anchor, naming every arrow it labels. Coinciding, measured on the drawn arrows: the same tip
// (within kJoinPx) and direction (within kJoinDeg), and the shorter arrow along the longer
// (its tail within kJoinPx of it): two full axes of one length then share their tail, and a
// dashed ghost axis, whose arrow is only its head (its shaft a dashed polyline,
// element_style.hpp), lies on the solid axis it coincides with. The same holds in the world
// (tolerances of a pixel there), so two axes that only line up along the line of sight stay
// apart. Only frame axes are joined
// (Quantity::FrameAxis): "=" between two axes says they are the same line, which is what the
// picture shows; two vectors that happen to look alike keep their own labels.
//
// In an animation (a JoinHistory shared by the frames, in order) a pair joined in the previous
// frame stays joined while it coincides within twice the tolerance, so a label does not flicker
// between one and two when the axes part by about a pixel. Part of the finishing pass
// (picture.cpp), on the projected arrows (DrawList::finished.arrows). No GL.

#include <set>
#include <string>
#include <vector>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// Coinciding arrows: tips (and the shorter's tail from the longer) within this many pixels
/// (at scale 1) ...
inline constexpr float kJoinPx = 1.0f;
/// ... and directions within this many degrees.
inline constexpr float kJoinDeg = 1.0f;

/// The joins of the previous frame of an animation, by the labels' keys (picture.hpp).
struct JoinHistory {
  std::set<std::string> pairs;  ///< "key of the first text\nkey of the second"
};

/// Which texts are drawn as one label. For every text of the list: lead[i] is the text whose
/// label shows it (i itself when it is drawn on its own or leads a joined label), and
/// members[i], for a lead, every text its label shows, in list order (i first); empty for the
/// others.
struct LabelJoins {
  std::vector<int> lead;
  std::vector<std::vector<int>> members;
  /// Whether text i leads a label that shows other texts too.
  bool joined(int i) const { return members[std::size_t(i)].size() > 1; }
};

/// Whether the drawn arrows a and b coincide within `factor` times the tolerances above (needs
/// list.finished.arrows).
bool arrowsCoincide(const DrawList& list, int a, int b, float factor = 1.0f);

/// The joins of `list` (its arrows projected: list.finished.arrows). keys: the texts' keys
/// (labelKey, picture.hpp); history: the previous frame's joins (read and replaced), or null
/// for a still.
LabelJoins joinCoincidingLabels(const DrawList& list, const std::vector<std::string>& keys,
                                JoinHistory* history = nullptr);

/// The spans of a joined label: the members' spans, " = " between them.
std::vector<TextSpan> joinedSpans(const DrawList& list, const std::vector<int>& members);

}  // namespace kinviz::render
