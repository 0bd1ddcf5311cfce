#include "render/finish/labels/label_beside_item.hpp"

#include <algorithm>
#include <cmath>

namespace kinviz::render {

Eigen::Vector2f besideShift(const Box2& box, const ItemAnchor& anchor, const Eigen::Vector2f& dir,
                            float gap) {
  const Eigen::Vector2f half(0.5f * (box.x1 - box.x0), 0.5f * (box.y1 - box.y0));
  const Eigen::Vector2f centre(0.5f * (box.x0 + box.x1), 0.5f * (box.y0 + box.y1));
  const float want = std::max(0.0f, anchor.radius + gap);
  // The distance from the anchor to a box of these half sizes centred at anchor + t dir grows
  // with t (from 0 inside the box): bisect for t where it is `want` (squared, both).
  const float want2 = want * want;
  const auto distance2 = [&](float t) {
    const float dx = std::max(std::abs(t * dir.x()) - half.x(), 0.0f);
    const float dy = std::max(std::abs(t * dir.y()) - half.y(), 0.0f);
    return dx * dx + dy * dy;
  };
  float lo = 0.0f, hi = half.x() + half.y() + want + 1.0f;
  while (distance2(hi) < want2) hi *= 2.0f;
  for (int i = 0; i < 16; ++i) {
    const float mid = 0.5f * (lo + hi);
    (distance2(mid) < want2 ? lo : hi) = mid;
  }
  return anchor.px + hi * dir - centre;
}

std::vector<Eigen::Vector2f> besideShifts(const Box2& box, const ItemAnchor& anchor,
                                          const std::vector<Eigen::Vector2f>& dirs,
                                          const std::vector<float>& gaps) {
  std::vector<Eigen::Vector2f> shifts;
  shifts.reserve(dirs.size() * gaps.size());
  for (const float gap : gaps)
    for (const Eigen::Vector2f& d : dirs) shifts.push_back(besideShift(box, anchor, d, gap));
  return shifts;
}

}  // namespace kinviz::render
