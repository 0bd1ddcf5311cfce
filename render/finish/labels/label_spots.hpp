#pragma once
// The candidate spots of one label and what each costs it alone, for label placement to choose
// among (label_placement.hpp, where the costs are described). Candidates: the preferred spot,
// rings of shifts round it (the near rings first; the far ones, a leader line's distance away,
// when asked for), spots just beside its item's points all round them (label_beside_item.hpp),
// and in an animation glides from the previous spot. Each costs its shift, the ink it covers
// (its own item's most) and lies near, the solids' faces under it, its reading direction, its
// distance from its item (a leader line's worth beyond the set distance) and its move from the
// previous spot. Only the cheapest few are kept (kKeptSpots), in order of cost. No GL.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <unordered_set>
#include <vector>

#include "render/finish/labels/ink_map.hpp"
#include "render/finish/labels/label_placement.hpp"

namespace kinviz::render {

/// The cost of covering ink (the ink box less a graze): a spot costing this much or more covers
/// ink or another label.
inline constexpr float kInkCost = 10000;
/// The spots kept per label for choosing among labels (twice as many once the far ones are
/// tried: they cost more than the near ones, which would otherwise keep them all out).
inline constexpr std::size_t kKeptSpots = 32;

/// One spot of one label.
struct Spot {
  Eigen::Vector2f shift{0, 0};
  Box2 halo{}, core{};  ///< the box with its halo; the ink box less the graze
  Box2 ink{};           ///< the ink box (labels keep their ink boxes apart, without a graze)
  float cost = 0;       ///< its own cost, without the other labels
  bool covers = false;  ///< it covers ink
  bool leader = false;  ///< beyond the set distance: a leader line from..to
  Eigen::Vector2f from{0, 0}, to{0, 0};
};

/// The cost of label a at spot a and label b at spot b, as each other's obstacles: on each
/// other's ink box or leader line as on ink, on each other's halo a little.
float pairCost(const Spot& a, const Spot& b, float scale);

/// The box less `d` on every side (at most to its centre).
Box2 shrunkBox(const Box2& b, float d);

/// Every candidate shift of `label` kept inside the image (when its preferred box is): near
/// (the preferred spot, the near rings, the spots beside its item) or far (the far rings).
std::vector<Eigen::Vector2f> candidateShifts(const LabelBox& label, float scale, bool far,
                                             int width, int height);

/// A box holding every spot a label's candidates can reach (its glides from a previous spot
/// too, when that lies near its preferred spot).
Box2 candidateReach(const LabelBox& label, float scale, const PlacementOptions& options);

/// The spots of one label.
class LabelSpots {
 public:
  /// own: the pieces of `ink` the label's items are made of; map: the picture's ink (with
  /// the fixed labels).
  LabelSpots(const LabelBox& label, const std::vector<InkPiece>& ink, std::vector<std::size_t> own,
             InkMap& map, const PlacementOptions& options, const LabelField& field);
  /// Tries the near candidates (and, in an animation, glides from the previous spot), and the
  /// far ones too when fewer than a few near ones are clear.
  void tryNear();
  /// Tries the spots a glide away from `from` (any way, and towards the best kept spots): an
  /// animated label's glides from its previous spot, and the refinement of a chosen spot, so
  /// that a picture's spots are where its next frame's glides would not move them. add: keep
  /// them besides the kept spots (the refinement), else only the cheapest kKeptSpots in all.
  void tryAround(const Eigen::Vector2f& from, bool add);
  /// Tries the far candidates (when not tried yet).
  void tryFar();
  bool triedFar() const { return far_tried_; }
  /// Whether it glides from a previous spot (an animation's frame after its first).
  bool glides() const { return previous_.has_value(); }
  /// Tries the preferred spot alone (a fixed label's one spot).
  void tryPreferred();
  /// The kept spots, cheapest first (the earlier tried first among equals).
  const std::vector<Spot>& kept() const { return kept_; }
  /// How many of the tried spots cover no ink.
  int clear() const { return clear_; }

 private:
  Spot cheap(const Eigen::Vector2f& shift) const;
  void complete(Spot& spot) const;
  float motion(const Eigen::Vector2f& shift) const;
  void consider(Eigen::Vector2f shift);
  void keep();

  const LabelBox& label_;
  const std::vector<InkPiece>& ink_;
  std::vector<std::size_t> own_;
  InkMap& map_;
  const PlacementOptions& options_;
  LabelField field_;
  float near_ = 0, limit_ = 0;
  std::optional<Eigen::Vector2f> previous_;
  bool inside_ = false;  ///< its preferred box lies inside the image: so do its spots
  bool far_tried_ = false;
  std::size_t capacity_ = kKeptSpots;
  int clear_ = 0;
  std::unordered_set<std::int64_t> seen_;
  std::vector<Spot> pool_, kept_;
};

}  // namespace kinviz::render
