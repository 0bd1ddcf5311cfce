#include "render/finish/labels/label_spots.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace kinviz::render {

namespace {

// The costs of a spot (label_placement.hpp), pixels and px^2 at scale 1; kInkCost in the header.
constexpr float kOwnInk = 50000;   // the label's ink box covers its own item's ink
constexpr float kInkArea = 20;     // per px^2 of ink covered
constexpr float kHaloArea = 1.0f;  // per px^2 of ink under the halo only
constexpr float kFaceArea = 0.3f;  // per px^2 of the ink box on a solid's face
constexpr float kLeader = 3000;    // beyond the set distance from its item, in a still
// In an animation a leader line that comes and goes is worse than another item passing under the
// label for a frame or two.
constexpr float kAnimatedLeader = 12000;
constexpr float kFarther = 4;      // per px farther from the item than the preferred spot
constexpr float kShift = 1;        // per px from the preferred spot
constexpr float kReading = 3;      // the worst reading direction (left of and below the item)
constexpr float kGlide = 0.2f;     // per px of a glide (at most glide_px) from the previous spot
constexpr float kFastGlide = 300;  // a glide of up to kFastGlideFactor times that
constexpr float kFastGlideFactor = 3;
constexpr float kJump = 30000;      // a move farther, half of it per frame unsettled ...
constexpr float kJumpFloor = 1000;  // ... down to this
constexpr float kJumpPx = 2;        // ... and per px of a fast glide or a jump
// A label grazes ink within this much of its ink box (px at scale 1): the census's tolerance.
constexpr float kGrazePx = 1.0f;
// Spots nearer the item than this (or than the preferred one) are all near (px at scale 1).
constexpr float kNearPx = 4.0f;

constexpr int kDirections = 16;
constexpr int kNearRings = 4;  // beyond, about 36 px out, lies a leader line's distance
constexpr int kRings = 8;
// The far rings are tried at once by a label with fewer clear near spots than this.
constexpr int kEnoughClear = 8;
constexpr int kBesideDirections = 24;

Box2 shifted(const Box2& b, const Eigen::Vector2f& s) {
  return {b.x0 + s.x(), b.y0 + s.y(), b.x1 + s.x(), b.y1 + s.y()};
}

float intersectionArea(const Box2& a, const Box2& b) {
  const float w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const float h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0.0f;
}

bool meet(const Box2& a, const Box2& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

// A box the finishing pass kept inside (against an edge) counts as inside despite rounding.
bool insideImage(const Box2& b, int width, int height) {
  constexpr float kSlack = 0.01f;
  return b.x0 >= -kSlack && b.y0 >= -kSlack && b.x1 <= float(width) + kSlack &&
         b.y1 <= float(height) + kSlack;
}

// The shift moved as little as needed to keep the shifted box inside the image.
Eigen::Vector2f keptInside(const Box2& b, Eigen::Vector2f s, int width, int height) {
  s.x() = std::clamp(s.x(), -b.x0, float(width) - b.x1);
  s.y() = std::clamp(s.y(), -b.y0, float(height) - b.y1);
  return s;
}

// Whether segment ab meets the box (Liang-Barsky clipping).
bool segmentMeetsBox(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Box2& box) {
  const Eigen::Vector2f d = b - a;
  float t0 = 0.0f, t1 = 1.0f;
  const std::array<float, 4> p = {-d.x(), d.x(), -d.y(), d.y()};
  const std::array<float, 4> q = {a.x() - box.x0, box.x1 - a.x(), a.y() - box.y0, box.y1 - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0f) {
      if (q[i] < 0.0f) return false;
      continue;
    }
    const float t = q[i] / p[i];
    if (p[i] < 0.0f) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return true;
}

Eigen::Vector2f centre(const Box2& b) {
  return {0.5f * (b.x0 + b.x1), 0.5f * (b.y0 + b.y1)};
}

}  // namespace

Box2 shrunkBox(const Box2& b, float d) {
  const float cx = 0.5f * (b.x0 + b.x1), cy = 0.5f * (b.y0 + b.y1);
  return {std::min(b.x0 + d, cx), std::min(b.y0 + d, cy), std::max(b.x1 - d, cx),
          std::max(b.y1 - d, cy)};
}

float pairCost(const Spot& a, const Spot& b, float scale) {
  if (!a.leader && !b.leader && !meet(a.halo, b.halo)) return 0.0f;
  float cost = 0.0f;
  const float core = intersectionArea(a.ink, b.ink);
  if (core > 0.0f) cost += kInkCost + kInkArea * core / (scale * scale);
  cost += kHaloArea * std::max(0.0f, intersectionArea(a.halo, b.halo) - core) / (scale * scale);
  if (b.leader && segmentMeetsBox(b.from, b.to, a.core)) cost += kInkCost;
  if (a.leader && segmentMeetsBox(a.from, a.to, b.core)) cost += kInkCost;
  return cost;
}

std::vector<Eigen::Vector2f> candidateShifts(const LabelBox& l, float scale, bool far, int width,
                                             int height) {
  std::vector<Eigen::Vector2f> shifts;
  const Box2& b = l.box;
  const float step = std::max(4.0f * scale, 0.45f * (b.y1 - b.y0));
  if (!far) shifts.push_back(Eigen::Vector2f::Zero());
  for (int k = far ? kNearRings + 1 : 1; k <= (far ? kRings : kNearRings); ++k)
    for (int j = 0; j < kDirections; ++j) {
      const float a = 2.0f * std::numbers::pi_v<float> * float(j) / float(kDirections);
      shifts.push_back(float(k) * step * Eigen::Vector2f(std::sin(a), -std::cos(a)));
    }
  if (!far) {
    std::vector<Eigen::Vector2f> dirs;
    for (int j = 0; j < kBesideDirections; ++j) {
      const float a = 2.0f * std::numbers::pi_v<float> * float(j) / float(kBesideDirections);
      dirs.push_back({std::sin(a), -std::cos(a)});
    }
    for (const ItemAnchor& anchor : l.anchors)
      for (const Eigen::Vector2f& s : besideShifts(b, anchor, dirs, {1.0f * scale, 5.0f * scale}))
        shifts.push_back(s);
  }
  if (insideImage(b, width, height))
    for (Eigen::Vector2f& s : shifts) s = keptInside(b, s, width, height);
  return shifts;
}

Box2 candidateReach(const LabelBox& l, float scale, const PlacementOptions& options) {
  const Box2& b = l.box;
  const float step = std::max(4.0f * scale, 0.45f * (b.y1 - b.y0));
  Box2 r = b;
  for (const ItemAnchor& a : l.anchors)
    r = {std::min(r.x0, a.px.x() - a.radius), std::min(r.y0, a.px.y() - a.radius),
         std::max(r.x1, a.px.x() + a.radius), std::max(r.y1, a.px.y() + a.radius)};
  const float glides = kFastGlideFactor * options.glide_px * scale + 2.0f * scale;
  const float grow = float(kRings) * step + (b.x1 - b.x0) + (b.y1 - b.y0) + glides;
  r = {r.x0 - grow, r.y0 - grow, r.x1 + grow, r.y1 + grow};
  if (!options.still && l.previous) {
    const Box2 p = shifted(b, *l.previous);
    r = {std::min(r.x0, p.x0 - glides), std::min(r.y0, p.y0 - glides),
         std::max(r.x1, p.x1 + glides), std::max(r.y1, p.y1 + glides)};
  }
  return r;
}

LabelSpots::LabelSpots(const LabelBox& label, const std::vector<InkPiece>& ink,
                       std::vector<std::size_t> own, InkMap& map, const PlacementOptions& options,
                       const LabelField& field)
    : label_(label), ink_(ink), own_(std::move(own)), map_(map), options_(options), field_(field) {
  const float scale = field.scale;
  const float pref = distanceToOwnInk(shrunkBox(label.box, label.margin), ink, own_);
  near_ = std::max(kNearPx * scale, pref);
  limit_ = std::max(options.leader_px * scale, pref + options.leader_after_px * scale);
  inside_ = insideImage(label.box, field.width, field.height);
  if (!options.still && label.previous)
    previous_ = inside_ ? keptInside(label.box, *label.previous, field.width, field.height)
                        : *label.previous;
}

float LabelSpots::motion(const Eigen::Vector2f& s) const {
  if (!previous_) return 0.0f;
  const float scale = field_.scale, glide = options_.glide_px * scale;
  const float d = (s - *previous_).norm();
  if (d <= glide + 1e-3f) return kGlide * d / scale;
  if (d <= kFastGlideFactor * glide + 1e-3f) return kFastGlide + kJumpPx * d / scale;
  const float jump = kJump / std::pow(2.0f, float(std::min(label_.unsettled, 8)));
  return std::max(kJumpFloor, jump) + kJumpPx * d / scale;
}

Spot LabelSpots::cheap(const Eigen::Vector2f& s) const {
  const float scale = field_.scale, area = scale * scale;
  Spot spot;
  spot.shift = s;
  spot.halo = shifted(label_.box, s);
  spot.core = shrunkBox(spot.halo, label_.margin + kGrazePx * scale);
  spot.ink = shrunkBox(spot.halo, label_.margin);
  float cost = kShift * s.norm() / scale + motion(s);
  const float in_core = map_.hard(spot.core);
  if (in_core > 0.0f) {
    spot.covers = true;
    cost += kInkCost + kInkArea * in_core / area;
    for (const std::size_t k : own_)
      if (!ink_[k].soft && boxMeetsInk(spot.core, ink_[k])) {
        cost += kOwnInk;
        break;
      }
  }
  cost += kHaloArea * std::max(0.0f, map_.hard(spot.halo) - in_core) / area;
  const Box2 ink_box = shrunkBox(spot.halo, label_.margin);
  cost += kFaceArea * map_.soft(ink_box) / area;
  if (!label_.anchors.empty()) {
    // Right of and a little above the item reads first.
    const Eigen::Vector2f v = centre(ink_box) - label_.anchors.front().px;
    const float n = v.norm();
    if (n > 1e-3f) cost += kReading * 0.5f * (1.0f - v.dot(Eigen::Vector2f(0.894f, -0.447f)) / n);
  }
  spot.cost = cost;
  return spot;
}

void LabelSpots::complete(Spot& spot) const {
  if (own_.empty()) return;
  const float scale = field_.scale;
  const Box2 ink_box = shrunkBox(spot.halo, label_.margin);
  const float d = distanceToOwnInk(ink_box, ink_, own_);
  spot.cost += kFarther * std::max(0.0f, d - near_) / scale;
  if (d > limit_) {
    spot.cost += options_.still ? kLeader : kAnimatedLeader;
    spot.leader = true;
    spot.to = label_.anchors.empty() ? centre(ink_box) : label_.anchors.front().px;
    spot.from = {std::clamp(spot.to.x(), ink_box.x0, ink_box.x1),
                 std::clamp(spot.to.y(), ink_box.y0, ink_box.y1)};
  }
}

void LabelSpots::consider(Eigen::Vector2f s) {
  if (inside_) s = keptInside(label_.box, s, field_.width, field_.height);
  // Each candidate once (to a quarter pixel).
  const std::int64_t key = (std::int64_t(std::lround(4.0f * s.x())) << 32) ^
                           std::int64_t(std::uint32_t(std::lround(4.0f * s.y())));
  if (seen_.insert(key).second) pool_.push_back(cheap(s));
}

void LabelSpots::keep() {
  // The cheapest of the pool and the kept ones, up to the capacity: a spot whose cheap part already
  // costs more than the last kept one is not completed.
  std::stable_sort(pool_.begin(), pool_.end(),
                   [](const Spot& a, const Spot& b) { return a.cost < b.cost; });
  for (Spot& spot : pool_) {
    clear_ += spot.cost < kInkCost ? 1 : 0;
    if (kept_.size() >= capacity_ && spot.cost >= kept_.back().cost) continue;
    complete(spot);
    const auto at = std::upper_bound(kept_.begin(), kept_.end(), spot.cost,
                                     [](float c, const Spot& x) { return c < x.cost; });
    kept_.insert(at, spot);
    if (kept_.size() > capacity_) kept_.pop_back();
  }
  pool_.clear();
}

void LabelSpots::tryNear() {
  const std::vector<Eigen::Vector2f> near =
      candidateShifts(label_, field_.scale, false, field_.width, field_.height);
  for (const Eigen::Vector2f& s : near) consider(s);
  if (previous_) consider(*previous_);
  const bool few_clear = std::count_if(pool_.begin(), pool_.end(), [](const Spot& x) {
                           return x.cost < kInkCost;
                         }) < kEnoughClear;
  keep();
  if (few_clear) tryFar();
  if (previous_) tryAround(*previous_, false);
}

void LabelSpots::tryAround(const Eigen::Vector2f& from, bool add) {
  // Gliding from `from` any way, and towards the best spots.
  const float glide = options_.glide_px * field_.scale;
  // The refinement's spots are added: cheaper ones near the preferred spot would otherwise push
  // out the clear spots farther away that the choice among the labels needs.
  if (add) capacity_ = kept_.size() + 2 * 8 + 2 * 8;
  for (int j = 0; j < 8; ++j) {
    const float a = float(j) * std::numbers::pi_v<float> / 4.0f;
    const Eigen::Vector2f d(std::cos(a), std::sin(a));
    consider(from + glide * d);
    consider(from + kFastGlideFactor * glide * d);
  }
  std::vector<Eigen::Vector2f> towards;
  for (std::size_t k = 0; k < std::min<std::size_t>(8, kept_.size()); ++k)
    towards.push_back(kept_[k].shift);
  for (const Eigen::Vector2f& t : towards) {
    const Eigen::Vector2f d = t - from;
    const float len = d.norm();
    if (len > glide) consider(from + d * (glide / len));
    if (len > kFastGlideFactor * glide) consider(from + d * (kFastGlideFactor * glide / len));
  }
  keep();
}

void LabelSpots::tryPreferred() {
  consider(Eigen::Vector2f::Zero());
  keep();
}

void LabelSpots::tryFar() {
  if (far_tried_) return;
  far_tried_ = true;
  capacity_ = 2 * kKeptSpots;
  for (const Eigen::Vector2f& s :
       candidateShifts(label_, field_.scale, true, field_.width, field_.height))
    consider(s);
  keep();
}

}  // namespace kinviz::render
