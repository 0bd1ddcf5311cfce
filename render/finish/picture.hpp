#pragma once
// The finishing pass: a draw list in world units -> the finished picture in output pixels
// (DrawList::finished, see draw_list.hpp). It projects every item (screen_geometry.hpp), lays
// out every text (text_layout.hpp), keeps labels inside the image, moves them off each other
// and off other items (label_placement.hpp), and gives a label that had to move away from the
// item it names a leader line back to it. Backends draw the result and decide nothing.
//
// In an animation, pass the same LabelHistory to every frame in order: a label then keeps its
// previous shift while that spot stays acceptable (hysteresis) and moves to a new spot by a
// few pixels per frame (kMaxLabelStepPx), so labels move continuously. No GL.

#include <map>
#include <optional>
#include <set>
#include <string>

#include "render/draw_list/draw_list.hpp"
#include "render/finish/labels/label_join.hpp"
#include "render/text/font.hpp"

namespace kinviz::render {

/// Change of a label's placement shift from one frame to the next (pixels at scale 1) when the
/// frames share a LabelHistory: at most this, or kCoveredStepFactor (label_placement.hpp) times
/// this while the label's previous spot is covered by another label or item.
inline constexpr float kMaxLabelStepPx = 3.0f;

/// A label that ends farther than kLeaderAfterPx from its item than at its preferred spot, and
/// more than kLeaderMinPx from it (pixels at scale 1), gets a leader line.
inline constexpr float kLeaderAfterPx = 8.0f;
inline constexpr float kLeaderMinPx = 26.0f;

/// What placement remembers from one frame to the next: each label's shift, by label key
/// (its plain text and how many labels before it in the list had the same text).
struct LabelHistory {
  std::map<std::string, Eigen::Vector2f> shifts;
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
