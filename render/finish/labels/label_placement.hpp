#pragma once
// Label placement: every world-anchored label takes a spot near the item it names where it
// covers no ink, chosen for all labels together by a cost (Christensen, Marks & Shieber 1995).
//
// Every drawn item is ink every label keeps off (label_ink.hpp), its own item included: a label
// across its own arrow hides what it names. Each label has candidate spots (label_spots.hpp):
// where the scene view put it (its preferred spot), rings of shifts round that, and spots just
// beside its item all round it (label_beside_item.hpp: beside the head or the point it names,
// and along the shaft of an arrow labelled at its middle). A spot costs
//   - much when the label's ink box covers ink (its own item's most), any ink at all, then by
//     the area covered; a little for ink under its halo only (it cuts it, but a gap reads better);
//   - a little for lying on a solid's face (a clear spot beside it is better; on a large body
//     the label stays on it);
//   - by its distance from the item beyond the preferred spot's, and a leader line's worth when
//     it is farther than the set distance (leader_px): such a label gets a leader line; in a
//     still a leader line is better than covering ink, in an animation (where it would come and
//     go) worse than another item passing under the label for a frame or two;
//   - by how far it is from the preferred spot, and a little for the reading direction (beside
//     and above the item reads first, left and below last);
//   - in an animation, by how far it is from the label's previous spot: staying costs nothing,
//     a glide of a few pixels a frame little (but more than it gains by nearing the preferred
//     spot alone, so an unchanging picture's labels stay put), a faster glide (three times as far)
//     more, a jump more than covering other ink for a frame, so a label keeps its spot while that
//     stays clear, glides off another item that comes over it (which has usually passed in a frame
//     or two), and jumps off its own item at once (it never lies across it) and off anything else,
//     or back from a leader line, only when it has been unsettled there for a few frames: a jump
//     costs half as much for each frame it has been unsettled;
// and two labels on each other, or a label on another's leader line, cost as ink does. The
// spots are chosen greedily (the labels with fewest clear spots first, each its cheapest given
// those placed), then improved in rounds (each label its cheapest given all the others) until
// no label moves; labels still on ink or on each other then try spots farther out, and the
// rounds go on. Deterministic. No GL.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "render/draw_list/draw_list.hpp"
#include "render/finish/labels/label_beside_item.hpp"
#include "render/finish/labels/label_ink.hpp"

namespace kinviz::render {

/// One label: its box at the preferred spot (inked glyphs grown by the halo margin), whether it
/// may move, the items it names (their ink is its own) and the points of them to try spots
/// round, the first where it is anchored.
struct LabelBox {
  Box2 box;
  float margin = 0;  ///< the halo margin: the box less it is the label's ink box
  bool movable = true;
  std::vector<ItemRef> items = {};
  std::vector<ItemAnchor> anchors = {};
  /// The shift this label had in the previous frame of an animation, if any ...
  std::optional<Eigen::Vector2f> previous = std::nullopt;
  /// ... and for how many frames up to that one it has been unsettled (LabelSpot::settled).
  int unsettled = 0;
};

/// What the labels are placed over: the picture's ink (label_ink.hpp) and its size.
struct LabelField {
  const std::vector<InkPiece>* ink = nullptr;
  int width = 0, height = 0;
  float scale = 1;  ///< the picture's scale: every pixel constant below is multiplied by it
};

/// A label's spot: its shift from the preferred spot, whether it is beyond the set distance
/// from its item (it then gets a leader line), and whether it is settled there: covering no ink
/// and no other label, without a leader line.
struct LabelSpot {
  Eigen::Vector2f shift{0, 0};
  bool leader = false;
  bool settled = true;
};

/// How placement weighs a spot; pixels and px^2 at scale 1.
struct PlacementOptions {
  bool still = true;          ///< no previous spots to keep (LabelBox::previous ignored)
  float leader_px = 26;       ///< the set distance from the item (label_ink to its ink)
  float leader_after_px = 8;  ///< ... or this much farther than the preferred spot, if more
  float glide_px = 3;         ///< an animated label's cheap move per frame
};

/// The spots of `labels`, in the order given. A label whose preferred box lies inside the
/// width x height image stays inside; fixed labels stay and are obstacles for the others.
std::vector<LabelSpot> placeLabels(const std::vector<LabelBox>& labels, const LabelField& field,
                                   const PlacementOptions& options = {});

/// The distance from `box` to the ink of the items a label names (0 when they meet, or when it
/// names none drawn): the set distance is measured so (label_census.hpp measures it alike).
float distanceToOwnInk(const Box2& box, const std::vector<InkPiece>& ink,
                       const std::vector<std::size_t>& own);

}  // namespace kinviz::render
