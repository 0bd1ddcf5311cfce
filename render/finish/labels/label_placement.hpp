#pragma once
// Label placement: moves world-anchored labels off each other and off the arrows and markers
// they would cover, so a figure with v_E, omega_IE and an axis letter at one point stays
// legible. Each label starts where the scene view put it (its preferred spot); a label that
// overlaps nothing there stays. Otherwise it takes the first clear candidate shift (rings of 16
// directions around the preferred spot, vertical ones first, up to about three text heights
// away; after the two nearest rings, spots just beside the item it names, all round it),
// nearness to the item it names first: a clear spot close to the item (within half of
// beside_px), else one beside it (within beside_px, no leader line needed), before one farther
// away; or the one with the least overlap when none is clear. In an animation a label with a
// previous shift moves continuously from it (LabelBox::previous). Solids are softer: a spot clear
// of them too is preferred, but a label does not leave its spot for a solid alone unless a
// fully clear spot is near. Greedy in order, fixed labels
// first: deterministic, and stable when the picture moves by a fraction of a pixel. No GL.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "render/draw_list/draw_list.hpp"
#include "render/finish/labels/label_beside_item.hpp"

namespace kinviz::render {

/// One label: its box at the preferred spot (inked glyphs with halo), whether it may move, and
/// the obstacle group it labels (its own arrow or point, a soft obstacle for it, like solids),
/// -1 for none.
struct LabelBox {
  Box2 box;
  bool movable = true;
  int owner = -1;
  /// The shift this label had in the previous frame of an animation, if any: it keeps it while
  /// that spot is about as good as the best one (hysteresis), goes back to its preferred spot
  /// once that is clear, and glides by at most max_step pixels per frame (see placeLabels).
  std::optional<Eigen::Vector2f> previous = std::nullopt;
  /// Where the item it names is (label_beside_item.hpp), if on screen: spots beside it all
  /// round are candidates too, tried after the two nearest rings.
  std::optional<ItemAnchor> item = std::nullopt;
};

/// The distance in pixels from `box` to the item that labels[label] names (0 when they touch),
/// for placeLabels to rank clear spots by; 0 for a label that names none.
using ItemDistance = std::function<float(std::size_t label, const Box2& box)>;

/// What labels should not cover, in pixels: thick segments (arrows) and discs (markers), and,
/// softer, the solids' outlines (convex polygons): a label leaves a solid when a spot clear of
/// everything is near, but stays on it (the disc of a rotating frame) rather than go far.
struct LabelObstacles {
  struct Segment {
    Eigen::Vector2f a, b;
    float half_width = 1;
    int group = -1;  ///< which arrow it is part of (LabelBox::owner), -1 for none
  };
  struct Disc {
    Eigen::Vector2f centre;
    float radius = 1;
    int group = -1;
  };
  std::vector<Segment> segments;
  std::vector<Disc> discs;
  std::vector<std::vector<Eigen::Vector2f>> solids;  ///< convex polygons
};

/// The convex hull of `points` (counter-clockwise in x right / y down pixels seen as a plain
/// xy plane; collinear points dropped); fewer than 3 points come back as they are.
std::vector<Eigen::Vector2f> convexHull(std::vector<Eigen::Vector2f> points);

/// The area of `box` covered by the convex polygon `hull`.
float coveredArea(const Box2& box, const std::vector<Eigen::Vector2f>& hull);

/// How much faster than max_step a label moves while its previous spot is covered.
inline constexpr float kCoveredStepFactor = 3.0f;

/// Returns the shift (pixels) to apply to each label, in the order given. Shifted boxes stay
/// inside the width x height image when the preferred one was. Fixed labels get (0, 0) and
/// are obstacles for all movable ones. max_step: the largest change of a shift from a label's
/// previous one (pixels), kCoveredStepFactor times that while the previous spot is covered.
/// item_distance (empty: every spot is near) and beside_px: how far from its item a label
/// still reads as beside it; clear spots within half of it come first, then those within it, then
/// the others, each group in the fixed order of shifts. An animated label leaves its previous spot
/// for a nearer group's as well as for a clearer spot. still: a still figure (no frames to keep
/// steady), where a spot beside the item clear of the solids too comes before a nearer one on a
/// solid; in an animation the nearer one on the solid wins.
std::vector<Eigen::Vector2f> placeLabels(const std::vector<LabelBox>& labels,
                                         const LabelObstacles& obstacles, int width, int height,
                                         float max_step = 3.0f,
                                         const ItemDistance& item_distance = {},
                                         float beside_px = 26.0f, bool still = false);

/// The overlap measure placeLabels minimises for `box` (area in px^2: other boxes count in
/// full, segments and discs at half weight; obstacles of group `owner` do not count; solids do
/// not count here). Exposed for tests.
float labelOverlap(const Box2& box, const std::vector<Box2>& placed,
                   const LabelObstacles& obstacles, int owner = -1);

}  // namespace kinviz::render
