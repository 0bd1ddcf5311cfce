#pragma once
// The finishing pass: a draw list in world units -> the finished picture in output pixels
// (DrawList::finished, see draw_list.hpp). It projects every item (screen_geometry.hpp), lays
// out every text (text_layout.hpp), keeps labels inside the image, places them all together
// off every drawn item, their own included, and off each other (label_ink.hpp,
// label_placement.hpp), and gives a label beyond the set distance from the item it names a
// leader line back to it. Backends draw the result and decide nothing.
//
// In an animation, pass the same LabelHistory to every frame in order: a label then keeps its
// previous spot while that stays clear, glides by a few pixels per frame (kMaxLabelStepPx, three
// times that off ink), and jumps only off its own item or when it has been unsettled for a few
// frames (label_placement.hpp). No GL.

#include <map>
#include <optional>
#include <set>
#include <string>

#include "render/draw_list/draw_list.hpp"
#include "render/finish/labels/label_join.hpp"
#include "render/text/font.hpp"

namespace kinviz::render {

/// A label's glide: the change of its placement shift from one frame to the next (pixels at
/// scale 1) that costs little when the frames share a LabelHistory (PlacementOptions::glide_px).
inline constexpr float kMaxLabelStepPx = 3.0f;

/// The set distance: a label that ends farther than kLeaderAfterPx from its item than at its
/// preferred spot, and more than kLeaderMinPx from it (pixels at scale 1, from its ink box to
/// the item's ink), gets a leader line.
inline constexpr float kLeaderAfterPx = 8.0f;
inline constexpr float kLeaderMinPx = 26.0f;

/// What placement remembers from one frame to the next: each label's shift, by label key
/// (its plain text and how many labels before it in the list had the same text).
struct LabelHistory {
  std::map<std::string, Eigen::Vector2f> shifts;
  /// For how many frames each label has been unsettled (label_placement.hpp), by label key;
  /// settled labels are not listed.
  std::map<std::string, int> unsettled;
  JoinHistory joins;  ///< which labels of coinciding axes were one label (label_join.hpp)
  /// The labels of vanishing vectors left out (label_vanishing_vector.hpp), by label key.
  std::set<std::string> unlabelled;
};

/// DejaVu Sans and Serif, loaded once per process on first use (thread-safe); throws when missing.
const FontSet& defaultFonts();

/// Finishes `list` (fills list.finished; list.finished.done afterwards). history: the previous
/// frame's placement (updated), or null for a still picture. Throws std::invalid_argument for
/// malformed UTF-8 in a text.
void finishPicture(DrawList& list, LabelHistory* history = nullptr);
/// The same with explicit fonts.
void finishPicture(DrawList& list, const FontSet& fonts, LabelHistory* history = nullptr);

/// The list a backend draws: `given` when it has been through finishPicture, else a finished
/// copy of it kept in `storage` (finished as a still). Backends call this instead of finishing a
/// list themselves.
const DrawList& finishedOrCopy(const DrawList& given, std::optional<DrawList>& storage);

/// A label's key in a LabelHistory (exposed for tests and the jump measurement).
std::string labelKey(const DrawList& list, int text);

}  // namespace kinviz::render
