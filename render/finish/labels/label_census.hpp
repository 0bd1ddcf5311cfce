#pragma once
// The label census of a finished picture: how many of its world-anchored labels cover ink (the
// ink of label_ink.hpp: their own item's, or another item's, another label's or a leader line),
// lie beyond the set distance from their item without a leader line, or have one; and, between
// two frames of an animation, how many labels jumped (moved more than a few pixels farther than
// the point they are anchored at). Label placement keeps the first counts at zero in a still;
// the tests and bench/label_ink_census.cpp measure them. No GL.

#include <string>
#include <vector>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// A label's ink box less this much on every side (pixels at scale 1) is what must meet no ink:
/// grazing a line with the outermost pixel of a glyph's box does not count.
inline constexpr float kCensusGrazePx = 1.0f;
/// A label that moved between two frames this much farther than its anchor point jumped
/// (pixels at scale 1).
inline constexpr float kCensusJumpPx = 4.0f;

struct LabelCensus {
  int labels = 0;      ///< world-anchored labels
  int over_own = 0;    ///< labels covering their own item's ink
  int over_other = 0;  ///< labels covering another item's ink, another label or a leader line
  /// Labels without a leader line beyond the set distance from their item: farther from its ink
  /// than kLeaderMinPx (picture.hpp), and than kLeaderAfterPx beyond their preferred spot.
  int beyond = 0;
  int leaders = 0;  ///< leader lines
  LabelCensus& operator+=(const LabelCensus& o);
};

/// The census of a finished picture (its list.finished).
LabelCensus labelCensus(const DrawList& list);

/// The plain text of every label of a finished picture that covers ink, one per line with what
/// it covers ("own" or the item kind): for a failing test's message.
std::string labelsOverInk(const DrawList& list);

/// One label's jump between two frames: its plain text, how much farther it moved than its
/// anchor and how much of that its placement shift changed (the rest is its preferred spot
/// moving about its anchor: the scene view's choice), pixels.
struct LabelJump {
  std::string label;
  float beyond = 0;
  float shift_change = 0;
};

/// How many labels of `now` jumped since `before` (two finished frames of one animation, the
/// labels matched by labelKey, picture.hpp); `largest`, when given, gets the largest such move
/// beyond the anchor's (pixels), jumps or not; `jumps`, when given, gets each jump.
int labelJumps(const DrawList& before, const DrawList& now, float* largest = nullptr,
               std::vector<LabelJump>* jumps = nullptr);

}  // namespace kinviz::render
