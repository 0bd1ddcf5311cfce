#include "render/finish/labels/label_placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "render/finish/convex_polygon.hpp"
#include "render/finish/labels/ink_map.hpp"
#include "render/finish/labels/label_spots.hpp"

namespace kinviz::render {

namespace {

// Rounds of improvement at most, before and after the labels left unsettled try far spots.
constexpr int kRounds = 8;
// Rounds of refinement at most (each moves a label by a glide).
constexpr int kRefinements = 6;

bool meet(const Box2& a, const Box2& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

Box2 unite(const Box2& a, const Box2& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

// The labels' choice among their spots (placeLabels): greedy, then rounds of improvement.
class Chooser {
 public:
  Chooser(std::vector<LabelSpots>& spots, const std::vector<LabelBox>& labels, float scale)
      : spots_(spots), labels_(labels), scale_(scale), chosen_(labels.size(), 0) {
    findNeighbours();
  }

  // Greedy: the labels with the fewest clear spots first, each its cheapest spot given those
  // placed (the fixed labels first of all).
  void greedy() {
    std::vector<bool> placed(labels_.size(), false);
    for (std::size_t i = 0; i < labels_.size(); ++i) {
      if (labels_[i].movable) {
        order_.push_back(i);
      } else {
        placed[i] = true;
      }
    }
    std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
      return spots_[a].clear() < spots_[b].clear();
    });
    for (const std::size_t i : order_) {
      chosen_[i] = cheapest(i, placed).first;
      placed[i] = true;
    }
  }

  // Rounds of improvement: each label its cheapest spot given all the others; a label is looked
  // at again only when a neighbour has moved since (all are, the first round).
  bool improve() {
    const std::vector<bool> placed(labels_.size(), true);
    std::vector<bool> dirty(labels_.size(), true);
    bool any = false;
    for (int round = 0; round < kRounds; ++round) {
      bool moved = false;
      for (const std::size_t i : order_) {
        if (!dirty[i]) continue;
        dirty[i] = false;
        const float now = costWith(i, chosen_[i], placed);
        const auto [best, best_cost] = cheapest(i, placed);
        if (best != chosen_[i] && best_cost < now - 1e-3f) {
          chosen_[i] = best;
          moved = any = true;
          for (const std::size_t j : neighbours_[i]) dirty[j] = true;
        }
      }
      if (!moved) break;
    }
    return any;
  }

  // Every movable label tries the spots a glide away from its chosen one (the candidates are
  // rings and directions, a few pixels apart); improve() then chooses again. A label gliding
  // from its previous spot has tried them already.
  void refine() {
    for (const std::size_t i : order_) {
      if (spots_[i].glides()) continue;
      const Spot was = spot(i);
      spots_[i].tryAround(was.shift, true);
      respotted(i, was);
    }
    findNeighbours();
  }

  // Whether label i's chosen spot covers ink or another label.
  bool onInk(std::size_t i) const {
    if (spot(i).cost >= kInkCost) return true;
    for (const std::size_t j : neighbours_[i])
      if (pairCost(spot(i), spot(j), scale_) >= kInkCost) return true;
    return false;
  }

  const Spot& spot(std::size_t i) const { return spots_[i].kept()[chosen_[i]]; }

  // After label i's spots changed (more were tried): its choice is the same spot again. Call
  // findNeighbours after the last.
  void respotted(std::size_t i, const Spot& was) {
    const auto& kept = spots_[i].kept();
    for (std::size_t s = 0; s < kept.size(); ++s)
      if (kept[s].shift == was.shift) chosen_[i] = s;
  }

  // Which labels can meet: their spots' boxes (and leader lines) overlap.
  void findNeighbours() {
    neighbours_.assign(labels_.size(), {});
    std::vector<Box2> reach(labels_.size());
    for (std::size_t i = 0; i < labels_.size(); ++i) {
      const auto& kept = spots_[i].kept();
      reach[i] = kept.front().halo;
      for (const Spot& s : kept) {
        reach[i] = unite(reach[i], s.halo);
        if (s.leader)
          reach[i] = unite(reach[i], unite({s.from.x(), s.from.y(), s.from.x(), s.from.y()},
                                           {s.to.x(), s.to.y(), s.to.x(), s.to.y()}));
      }
    }
    for (std::size_t i = 0; i < labels_.size(); ++i)
      for (std::size_t j = i + 1; j < labels_.size(); ++j)
        if (meet(reach[i], reach[j])) {
          neighbours_[i].push_back(j);
          neighbours_[j].push_back(i);
        }
  }

 private:
  float costWith(std::size_t i, std::size_t s, const std::vector<bool>& placed) const {
    const Spot& a = spots_[i].kept()[s];
    float cost = a.cost;
    for (const std::size_t j : neighbours_[i])
      if (placed[j]) cost += pairCost(a, spot(j), scale_);
    return cost;
  }

  std::pair<std::size_t, float> cheapest(std::size_t i, const std::vector<bool>& placed) const {
    std::size_t best = 0;
    float best_cost = std::numeric_limits<float>::infinity();
    // The spots are in order of their own cost, which the others only add to.
    const auto& kept = spots_[i].kept();
    for (std::size_t s = 0; s < kept.size() && kept[s].cost < best_cost; ++s) {
      const float c = costWith(i, s, placed);
      if (c < best_cost) best_cost = c, best = s;
    }
    return {best, best_cost};
  }

  std::vector<LabelSpots>& spots_;
  const std::vector<LabelBox>& labels_;
  float scale_;
  std::vector<std::size_t> chosen_, order_;
  std::vector<std::vector<std::size_t>> neighbours_;
};

}  // namespace

float distanceToOwnInk(const Box2& box, const std::vector<InkPiece>& ink,
                       const std::vector<std::size_t>& own) {
  if (own.empty()) return 0.0f;
  float best = std::numeric_limits<float>::infinity();
  for (const std::size_t k : own) {
    const InkPiece& piece = ink[k];
    // A piece farther than the best so far by its bounds alone is skipped.
    const Box2& pb = piece.bounds;
    const float dx = std::max({pb.x0 - box.x1, 0.0f, box.x0 - pb.x1});
    const float dy = std::max({pb.y0 - box.y1, 0.0f, box.y0 - pb.y1});
    if (dx * dx + dy * dy >= best * best) continue;
    best = std::min(best, boxToInk(box, piece));
    if (best <= 0.0f) return 0.0f;
  }
  return best;
}

std::vector<LabelSpot> placeLabels(const std::vector<LabelBox>& labels, const LabelField& field,
                                   const PlacementOptions& options) {
  static const std::vector<InkPiece> kNoInk;
  const std::vector<InkPiece>& ink = field.ink ? *field.ink : kNoInk;
  const float scale = field.scale;
  // The map of the ink, over the window of the picture the candidates can reach; one map per
  // thread, its memory kept from picture to picture (frames of an animation).
  Box2 window{float(field.width), float(field.height), 0.0f, 0.0f};
  for (const LabelBox& l : labels)
    if (l.movable) window = unite(window, candidateReach(l, scale, options));
  const int wx0 = std::max(0, int(std::floor(window.x0)));
  const int wy0 = std::max(0, int(std::floor(window.y0)));
  const int wx1 = std::min(field.width, int(std::ceil(window.x1)) + 1);
  const int wy1 = std::min(field.height, int(std::ceil(window.y1)) + 1);
  thread_local InkMap map;
  map.reset(wx0, wy0, std::max(wx0, wx1), std::max(wy0, wy1));
  for (const InkPiece& piece : ink) map.add(piece);
  // The fixed labels (the legend, a title) are ink for the others.
  for (const LabelBox& l : labels)
    if (!l.movable) map.addBox(shrunkBox(l.box, l.margin));

  // Every label's spots: a fixed label has one.
  std::map<std::pair<int, int>, std::vector<std::size_t>> pieces_of;
  for (std::size_t k = 0; k < ink.size(); ++k)
    pieces_of[{int(ink[k].item.kind), ink[k].item.index}].push_back(k);
  PlacementOptions fixed_options = options;
  fixed_options.still = true;
  std::vector<LabelSpots> spots;
  spots.reserve(labels.size());
  for (const LabelBox& l : labels) {
    std::vector<std::size_t> own;
    for (const ItemRef& r : l.items) {
      const auto it = pieces_of.find({int(r.kind), r.index});
      if (it != pieces_of.end()) own.insert(own.end(), it->second.begin(), it->second.end());
    }
    spots.emplace_back(l, ink, std::move(own), map, l.movable ? options : fixed_options, field);
    if (l.movable) {
      spots.back().tryNear();
    } else {
      spots.back().tryPreferred();
    }
  }

  Chooser chooser(spots, labels, scale);
  chooser.greedy();
  chooser.improve();
  // Labels left on ink (on other labels, where the map saw room near) try far spots too, and
  // the rounds go on.
  bool more = false;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!labels[i].movable || !chooser.onInk(i) || spots[i].triedFar()) continue;
    const Spot was = chooser.spot(i);
    spots[i].tryFar();
    chooser.respotted(i, was);
    more = true;
  }
  if (more) {
    chooser.findNeighbours();
    chooser.improve();
  }
  // Refined a glide at a time: the chosen spots are then where the next frame of an animation
  // would keep them (its glides find nothing cheaper), so an unchanging picture's labels stay put.
  for (int round = 0; round < kRefinements; ++round) {
    chooser.refine();
    if (!chooser.improve()) break;
  }

  std::vector<LabelSpot> out(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!labels[i].movable) continue;
    const Spot& s = chooser.spot(i);
    out[i] = {s.shift, s.leader, !s.leader && !chooser.onInk(i)};
  }
  return out;
}

}  // namespace kinviz::render
