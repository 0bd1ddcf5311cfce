#include "render/finish/labels/label_join.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace kinviz::render {
namespace {

// The arrow text i labels when it may be joined (a world label beyond the tip of a drawn frame
// axis), or -1.
int jointArrow(const DrawList& list, std::size_t i) {
  const Text& t = list.texts[i];
  if (t.screen_space || t.spans.empty() || t.names.kind != ItemKind::Arrow) return -1;
  const int k = t.names.index;
  if (k < 0 || std::size_t(k) >= list.arrows.size() ||
      std::size_t(k) >= list.finished.arrows.size())
    return -1;
  const Arrow& a = list.arrows[std::size_t(k)];
  if (a.quantity != Quantity::FrameAxis) return -1;
  // An axis letter is anchored at its tip; a frame's name, at its first axis's tail, is not
  // one.
  if ((t.anchor - a.head).norm() > 1e-5f * (1.0f + a.head.norm())) return -1;
  return list.finished.arrows[std::size_t(k)].visible ? k : -1;
}

float angleDeg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  // atan2 of |a x b| and a . b: exact near 0, where acos of the dot product is not.
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0f / std::numbers::pi_v<float>;
}

std::string pairKey(const std::vector<std::string>& keys, int a, int b) {
  return keys[std::size_t(a)] + "\n" + keys[std::size_t(b)];
}

// Distance from p to the segment ab (2D or 3D).
template <typename V>
float distanceToSegment(const V& p, const V& a, const V& b) {
  const V ab = b - a;
  const float den = ab.squaredNorm();
  const float t = den > 0.0f ? std::clamp((p - a).dot(ab) / den, 0.0f, 1.0f) : 0.0f;
  return (p - (a + t * ab)).norm();
}

int root(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i)
    i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
  return i;
}

}  // namespace

bool arrowsCoincide(const DrawList& list, int a, int b, float factor) {
  const ScreenArrow& sa = list.finished.arrows.at(std::size_t(a));
  const ScreenArrow& sb = list.finished.arrows.at(std::size_t(b));
  if (!sa.visible || !sb.visible) return false;
  const float px = factor * kJoinPx * list.scale;
  const float deg = factor * kJoinDeg;
  // On screen, as drawn: the same tip and direction, the shorter along the longer.
  const ScreenArrow& ls = sa.length >= sb.length ? sa : sb;
  const ScreenArrow& ss = sa.length >= sb.length ? sb : sa;
  const Eigen::Vector3f da(sa.dir.x(), sa.dir.y(), 0), db(sb.dir.x(), sb.dir.y(), 0);
  if ((sa.tip - sb.tip).norm() > px || angleDeg(da, db) > deg ||
      distanceToSegment(ss.tail, ls.tail, ls.tip) > px)
    return false;
  // In the world too: not two axes that only line up along the line of sight.
  const Arrow& wa = list.arrows[std::size_t(a)];
  const Arrow& wb = list.arrows[std::size_t(b)];
  const float world_px = px * list.camera.worldPerPixel(wa.head, list.height);
  const Eigen::Vector3f ua = wa.head - wa.tail, ub = wb.head - wb.tail;
  const Arrow& lw = ua.squaredNorm() >= ub.squaredNorm() ? wa : wb;
  const Arrow& sw = ua.squaredNorm() >= ub.squaredNorm() ? wb : wa;
  return (wa.head - wb.head).norm() <= world_px && angleDeg(ua, ub) <= deg &&
         distanceToSegment(sw.tail, lw.tail, lw.head) <= world_px;
}

LabelJoins joinCoincidingLabels(const DrawList& list, const std::vector<std::string>& keys,
                                JoinHistory* history) {
  const std::size_t n = list.texts.size();
  LabelJoins joins;
  joins.lead.resize(n);
  std::iota(joins.lead.begin(), joins.lead.end(), 0);
  joins.members.assign(n, {});
  std::vector<int> candidates;
  std::vector<int> arrow(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    arrow[i] = jointArrow(list, i);
    if (arrow[i] >= 0) candidates.push_back(int(i));
  }
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t p = 0; p < candidates.size(); ++p) {
    for (std::size_t q = p + 1; q < candidates.size(); ++q) {
      const int i = candidates[p], j = candidates[q];
      const int a = arrow[std::size_t(i)], b = arrow[std::size_t(j)];
      if (a == b) continue;  // two labels of one arrow are not a join
      // A pair joined in the previous frame holds while it coincides within twice the
      // tolerance (no flicker).
      const bool was = history && history->pairs.count(pairKey(keys, i, j)) > 0;
      if (arrowsCoincide(list, a, b, was ? 2.0f : 1.0f)) {
        const int ri = root(parent, i), rj = root(parent, j);
        parent[std::size_t(std::max(ri, rj))] = std::min(ri, rj);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const int r = root(parent, int(i));
    joins.lead[i] = r;
    joins.members[std::size_t(r)].push_back(int(i));
  }
  if (history) {
    history->pairs.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& m = joins.members[i];
      for (std::size_t p = 0; p < m.size(); ++p)
        for (std::size_t q = p + 1; q < m.size(); ++q)
          history->pairs.insert(pairKey(keys, m[p], m[q]));
    }
  }
  return joins;
}

std::vector<TextSpan> joinedSpans(const DrawList& list, const std::vector<int>& members) {
  std::vector<TextSpan> spans;
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (k > 0) {
      TextSpan equals;
      equals.text = " = ";
      equals.serif = true;
      spans.push_back(equals);
    }
    const std::vector<TextSpan>& s = list.texts[std::size_t(members[k])].spans;
    spans.insert(spans.end(), s.begin(), s.end());
  }
  return spans;
}

}  // namespace kinviz::render
