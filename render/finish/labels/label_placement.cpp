#include "render/finish/labels/label_placement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace kinviz::render {

namespace {

constexpr int kDirections = 16;
constexpr int kRings = 6;
// Overlap (px^2) below which a label stays where it is: a corner of halo on a line is fine.
constexpr float kNegligible = 2.0f;
// Cost per pixel of shift when no spot is clear: among equal overlaps the nearest wins.
constexpr float kShiftCost = 0.02f;

float intersectionArea(const Box2& a, const Box2& b) {
  const float w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const float h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0.0f;
}

// Length of segment ab inside box (Liang-Barsky clipping).
float clippedLength(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Box2& box) {
  const Eigen::Vector2f d = b - a;
  float t0 = 0.0f, t1 = 1.0f;
  const std::array<float, 4> p = {-d.x(), d.x(), -d.y(), d.y()};
  const std::array<float, 4> q = {a.x() - box.x0, box.x1 - a.x(), a.y() - box.y0, box.y1 - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0f) {
      if (q[i] < 0.0f) return 0.0f;  // parallel and outside
      continue;
    }
    const float t = q[i] / p[i];
    if (p[i] < 0.0f) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return 0.0f;
  }
  return (t1 - t0) * d.norm();
}

Box2 shifted(const Box2& b, const Eigen::Vector2f& s) {
  return {b.x0 + s.x(), b.y0 + s.y(), b.x1 + s.x(), b.y1 + s.y()};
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

// Twice the signed area of triangle o, a, b (positive when a -> b turns counter-clockwise).
float cross(const Eigen::Vector2f& o, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// The overlap with the segments and discs whose group passes `counts`.
template <typename Counts>
float itemOverlap(const Box2& box, const LabelObstacles& obstacles, Counts counts) {
  float cost = 0.0f;
  for (const LabelObstacles::Segment& s : obstacles.segments) {
    if (!counts(s.group)) continue;
    const float hw = s.half_width;
    const Box2 grown{box.x0 - hw, box.y0 - hw, box.x1 + hw, box.y1 + hw};
    cost += 0.5f * clippedLength(s.a, s.b, grown) * 2.0f * hw;
  }
  for (const LabelObstacles::Disc& d : obstacles.discs) {
    if (!counts(d.group)) continue;
    const Box2 square{d.centre.x() - d.radius, d.centre.y() - d.radius, d.centre.x() + d.radius,
                      d.centre.y() + d.radius};
    cost += 0.5f * (std::numbers::pi_v<float> / 4.0f) * intersectionArea(box, square);
  }
  return cost;
}

float solidOverlap(const Box2& box, const LabelObstacles& obstacles) {
  float area = 0.0f;
  for (const auto& hull : obstacles.solids) area += coveredArea(box, hull);
  return area;
}

}  // namespace

std::vector<Eigen::Vector2f> convexHull(std::vector<Eigen::Vector2f> p) {
  if (p.size() < 3) return p;
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  // Andrew's monotone chain.
  std::vector<Eigen::Vector2f> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0.0f) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(h[k - 2], h[k - 1], p[i]) <= 0.0f) --k;
    h[k++] = p[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;
}

float coveredArea(const Box2& box, const std::vector<Eigen::Vector2f>& hull) {
  if (hull.size() < 3) return 0.0f;
  // Clip the polygon by the box's four half-planes (Sutherland-Hodgman), then the shoelace.
  std::vector<Eigen::Vector2f> poly = hull, next;
  const auto clip = [&](auto inside, auto cut) {
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2f& a = poly[i];
      const Eigen::Vector2f& b = poly[(i + 1) % poly.size()];
      const bool ia = inside(a), ib = inside(b);
      if (ia) next.push_back(a);
      if (ia != ib) next.push_back(cut(a, b));
    }
    std::swap(poly, next);
  };
  const auto atX = [](float x) {
    return [x](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
      const float t = (x - a.x()) / (b.x() - a.x());
      return Eigen::Vector2f(x, a.y() + t * (b.y() - a.y()));
    };
  };
  const auto atY = [](float y) {
    return [y](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
      const float t = (y - a.y()) / (b.y() - a.y());
      return Eigen::Vector2f(a.x() + t * (b.x() - a.x()), y);
    };
  };
  clip([&](const Eigen::Vector2f& q) { return q.x() >= box.x0; }, atX(box.x0));
  if (poly.empty()) return 0.0f;
  clip([&](const Eigen::Vector2f& q) { return q.x() <= box.x1; }, atX(box.x1));
  if (poly.empty()) return 0.0f;
  clip([&](const Eigen::Vector2f& q) { return q.y() >= box.y0; }, atY(box.y0));
  if (poly.empty()) return 0.0f;
  clip([&](const Eigen::Vector2f& q) { return q.y() <= box.y1; }, atY(box.y1));
  float twice = 0.0f;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2f& a = poly[i];
    const Eigen::Vector2f& b = poly[(i + 1) % poly.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5f * std::abs(twice);
}

float labelOverlap(const Box2& box, const std::vector<Box2>& placed,
                   const LabelObstacles& obstacles, int owner) {
  float cost = 0.0f;
  for (const Box2& p : placed) cost += intersectionArea(box, p);
  return cost + itemOverlap(box, obstacles, [owner](int g) { return owner < 0 || g != owner; });
}

namespace {

// The greedy placement of the movable labels in `order` (placeLabels).
std::vector<Eigen::Vector2f> placeInOrder(const std::vector<LabelBox>& labels,
                                          const std::vector<std::size_t>& order,
                                          const LabelObstacles& obstacles, int width, int height,
                                          float max_step, const ItemDistance& item_distance,
                                          float beside_px, bool still) {
  std::vector<Eigen::Vector2f> shifts(labels.size(), Eigen::Vector2f::Zero());
  std::vector<Box2> placed;
  placed.reserve(labels.size());
  for (const LabelBox& l : labels) {
    if (!l.movable) placed.push_back(l.box);
  }
  // Directions in order of preference: straight up and down first (labels are wider than tall,
  // so vertical moves are the short ones), then alternately nearer the horizontal.
  constexpr std::array<int, kDirections> kOrder = {0, 8,  1, 15, 7, 9,  2, 14,
                                                   6, 10, 3, 13, 5, 11, 4, 12};
  std::array<Eigen::Vector2f, kDirections> dirs;
  for (int j = 0; j < kDirections; ++j) {
    const float a =
        2.0f * std::numbers::pi_v<float> * float(kOrder[std::size_t(j)]) / float(kDirections);
    dirs[std::size_t(j)] = {std::sin(a), -std::cos(a)};  // 0: up, 4: right, 8: down
  }
  const std::vector<Eigen::Vector2f> beside_dirs(dirs.begin(), dirs.end());
  for (const std::size_t i : order) {
    const LabelBox& l = labels[i];
    if (!l.movable) continue;
    const Box2& b = l.box;
    // The first clear spot in a fixed order, not the least overlap: the choice then does not
    // flip between two nearly equal spots when the picture moves by a fraction of a pixel.
    // Clear of everything (solids too) first; else clear of labels, arrows and markers.
    const auto hard = [&](const Box2& c) { return labelOverlap(c, placed, obstacles, l.owner); };
    // Soft: the solids, and the label's own arrow or point (it belongs next to them).
    const auto own = [&](const Box2& c) {
      return l.owner < 0 ? 0.0f : itemOverlap(c, obstacles, [&](int g) { return g == l.owner; });
    };
    const auto soft = [&](const Box2& c) { return solidOverlap(c, obstacles) + own(c); };
    // How near its item a spot is: 0 close to it, 1 beside it, 2 farther (a leader's case).
    const auto nearness = [&](const Box2& c) {
      if (!item_distance) return 0;
      const float d = item_distance(i, c);
      return d <= 0.5f * beside_px ? 0 : d <= beside_px ? 1 : 2;
    };
    Eigen::Vector2f best = Eigen::Vector2f::Zero();
    // Touching a solid with a little halo is fine: a twentieth of the label's box.
    const float soft_ok = std::max(kNegligible, 0.05f * (b.x1 - b.x0) * (b.y1 - b.y0));
    const bool hard_clear_here = hard(b) <= kNegligible;
    if (!hard_clear_here || soft(b) > soft_ok) {
      const bool inside = insideImage(b, width, height);
      const float step = std::max(4.0f, 0.45f * (b.y1 - b.y0));
      struct Candidate {
        Eigen::Vector2f shift;
        // The order of trial: 0 and 1 a ring's spot close to / beside the item (nearness()),
        // 2 a spot just beside the item, all round it (label_beside_item.hpp), 3 any farther.
        int rank;
        int ring;
      };
      std::vector<Candidate> candidates;
      const auto add = [&](const Eigen::Vector2f& s, int ring, bool round_item) {
        const Eigen::Vector2f kept = inside ? keptInside(b, s, width, height) : s;
        const int near = nearness(shifted(b, kept));
        candidates.push_back({kept, near == 2 ? 3 : round_item ? 2 : near, ring});
      };
      for (int k = 1; k <= kRings; ++k)
        for (const Eigen::Vector2f& dir : dirs) add(float(k) * step * dir, k, false);
      // Round the item, close and a little off, when no ring's spot near it is clear: only for
      // a label on another label, arrow or marker (one merely on a solid does not go round its
      // item, where it would take the spot of a label placed after it).
      if (l.item && !hard_clear_here) {
        const float h = b.y1 - b.y0;
        for (const Eigen::Vector2f& s : besideShifts(b, *l.item, beside_dirs, {0.1f * h, 0.4f * h}))
          add(s, 2, true);
      }
      // Nearer the item first; within that, rings outwards, directions in their order.
      std::stable_sort(candidates.begin(), candidates.end(),
                       [](const Candidate& p, const Candidate& q) { return p.rank < q.rank; });
      bool found = false;
      // Per rank, nearest first: a fully clear spot, else one clear of all but a solid (a
      // label beside its item on a body reads better than one far off with a leader line). In a
      // still, beside the item (rank 0 or 1: no leader line) a fully clear spot comes before
      // one on a solid nearer the item (a label straddling a body's outline at a crowded spot
      // reads worse than one clear beside it); an animation keeps the nearer one (the body
      // carries it along, while clear spots beside the item come and go as the bodies move and a
      // label chasing them would glide far, with a leader line). A label clear of all but a solid
      // here only looks two rings out and no farther from its item, and takes a spot on a solid
      // only to get off its own arrow.
      const int near_here = nearness(b);
      const int rank_here = near_here == 2 ? 3 : near_here;
      const bool off_own = own(b) > soft_ok;
      using Pass = std::pair<int, bool>;  // rank, strict (clear of solids too)
      constexpr std::array<Pass, 8> kAnimationPasses = {{{0, true},
                                                         {0, false},
                                                         {1, true},
                                                         {1, false},
                                                         {2, true},
                                                         {2, false},
                                                         {3, true},
                                                         {3, false}}};
      constexpr std::array<Pass, 8> kStillPasses = {{{0, true},
                                                     {1, true},
                                                     {0, false},
                                                     {1, false},
                                                     {2, true},
                                                     {2, false},
                                                     {3, true},
                                                     {3, false}}};
      for (const auto& [tier, strict] : still ? kStillPasses : kAnimationPasses) {
        if (hard_clear_here && (tier > std::max(rank_here, 1) || (!strict && !off_own))) continue;
        for (const Candidate& c : candidates) {
          if (c.rank != tier || (hard_clear_here && c.ring > 2)) continue;
          const Box2 moved = shifted(b, c.shift);
          if (hard(moved) > kNegligible) continue;
          if (strict ? soft(moved) <= soft_ok : own(moved) <= soft_ok) {
            best = c.shift;
            found = true;
            break;
          }
        }
        if (found) break;
      }
      if (!found && !hard_clear_here) {
        float best_cost = std::numeric_limits<float>::infinity();
        for (const Candidate& c : candidates) {
          const float overlap = hard(shifted(b, c.shift));
          if (overlap <= kNegligible) {
            best = c.shift;
            found = true;
            break;
          }
          // No clear spot at all: the least overlap, nearer spots winning ties.
          const float cost = overlap + kShiftCost * c.shift.norm();
          if (cost < best_cost) {
            best_cost = cost;
            best = c.shift;
          }
        }
      }
    }
    if (l.previous) {
      // Temporal coherence: stay at the previous spot while it is about as good as the fresh
      // choice (hysteresis of a 25th of the box) and beside the item unless the fresh choice is
      // not either (then it is worth a move: no leader line), go home once the
      // preferred spot is good, and move there continuously.
      const bool inside = insideImage(b, width, height);
      const Eigen::Vector2f prev = inside ? keptInside(b, *l.previous, width, height) : *l.previous;
      const float area = (b.x1 - b.x0) * (b.y1 - b.y0);
      const float hysteresis = std::max(4.0f * kNegligible, 0.04f * area);
      Eigen::Vector2f target = best;
      if (!best.isZero()) {
        const Box2 at_prev = shifted(b, prev), at_best = shifted(b, best);
        if (hard(at_prev) <= hard(at_best) + 2.0f * kNegligible &&
            soft(at_prev) <= soft(at_best) + hysteresis &&
            (nearness(at_prev) < 2 || nearness(at_best) == 2))
          target = prev;
      }
      // A label whose spot has become covered moves away faster, still continuously: a label
      // that jumped would be lost by the eye.
      const bool covered = hard(shifted(b, prev)) > hysteresis;
      const float reach = covered ? kCoveredStepFactor * max_step : max_step;
      const Eigen::Vector2f step = target - prev;
      const float len = step.norm();
      best = len > reach ? Eigen::Vector2f(prev + step * (reach / len)) : target;
      // On the way, step round what the straight step would cover (up to 60 degrees aside,
      // still nearer the target each frame).
      if (len > reach && hard(shifted(b, best)) > kNegligible) {
        const Eigen::Vector2f u = step / len;
        for (const float deg : {30.0f, -30.0f, 60.0f, -60.0f}) {
          const float a = deg * std::numbers::pi_v<float> / 180.0f;
          const Eigen::Vector2f d(std::cos(a) * u.x() - std::sin(a) * u.y(),
                                  std::sin(a) * u.x() + std::cos(a) * u.y());
          const Eigen::Vector2f aside = prev + reach * d;
          if (hard(shifted(b, aside)) <= kNegligible) {
            best = aside;
            break;
          }
        }
      }
      if (inside) best = keptInside(b, best, width, height);
    }
    shifts[i] = best;
    placed.push_back(shifted(b, best));
  }
  return shifts;
}

}  // namespace

std::vector<Eigen::Vector2f> placeLabels(const std::vector<LabelBox>& labels,
                                         const LabelObstacles& obstacles, int width, int height,
                                         float max_step, const ItemDistance& item_distance,
                                         float beside_px, bool still) {
  std::vector<std::size_t> order(labels.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto place = [&](const std::vector<std::size_t>& o) {
    return placeInOrder(labels, o, obstacles, width, height, max_step, item_distance, beside_px,
                        still);
  };
  std::vector<Eigen::Vector2f> shifts = place(order);
  if (!item_distance) return shifts;
  // The labels the greedy order left far from their items (a leader line's case) and how much
  // ink the labels cover in all: a label placed early may have taken the one free spot beside
  // the item of one placed later. Those labels then choose first, and that placement is kept
  // when it leaves fewer of them far and covers no more.
  const auto far = [&](const std::vector<Eigen::Vector2f>& sh) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < labels.size(); ++i)
      if (labels[i].movable && item_distance(i, shifted(labels[i].box, sh[i])) > beside_px &&
          item_distance(i, labels[i].box) <= beside_px)
        out.push_back(i);
    return out;
  };
  const auto covered = [&](const std::vector<Eigen::Vector2f>& sh) {
    std::vector<Box2> boxes;
    for (std::size_t i = 0; i < labels.size(); ++i) boxes.push_back(shifted(labels[i].box, sh[i]));
    float sum = 0.0f;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (!labels[i].movable) continue;
      std::vector<Box2> others = boxes;
      others.erase(others.begin() + std::ptrdiff_t(i));
      sum += labelOverlap(boxes[i], others, obstacles, labels[i].owner);
    }
    return sum;
  };
  const std::vector<std::size_t> first = far(shifts);
  if (first.empty()) return shifts;
  std::vector<std::size_t> again = first;
  for (const std::size_t i : order)
    if (std::find(first.begin(), first.end(), i) == first.end()) again.push_back(i);
  std::vector<Eigen::Vector2f> other = place(again);
  if (far(other).size() < first.size() && covered(other) <= covered(shifts) + 2.0f * kNegligible)
    shifts = std::move(other);
  return shifts;
}

}  // namespace kinviz::render
