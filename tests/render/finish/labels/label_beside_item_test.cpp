#include "render/finish/labels/label_beside_item.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace kinviz::render {
namespace {

Box2 moved(const Box2& b, const Eigen::Vector2f& s) {
  return {b.x0 + s.x(), b.y0 + s.y(), b.x1 + s.x(), b.y1 + s.y()};
}

// The distance from point p to box b (0 inside).
float distance(const Eigen::Vector2f& p, const Box2& b) {
  const float dx = std::max({b.x0 - p.x(), 0.0f, p.x() - b.x1});
  const float dy = std::max({b.y0 - p.y(), 0.0f, p.y() - b.y1});
  return std::hypot(dx, dy);
}

TEST(BesideShift, PutsTheBoxTheGapOffTheItemInTheGivenDirection) {
  const Box2 box{300, 50, 340, 70};  // 40 x 20, anywhere: only its size matters
  const ItemAnchor item{{100, 200}, 5.0f};
  for (const Eigen::Vector2f& dir :
       {Eigen::Vector2f(0, -1), Eigen::Vector2f(1, 0), Eigen::Vector2f(0, 1),
        Eigen::Vector2f(-1, 0), Eigen::Vector2f(1, 1).normalized(),
        Eigen::Vector2f(-2, 1).normalized()}) {
    const Box2 b = moved(box, besideShift(box, item, dir, 3.0f));
    EXPECT_NEAR(distance(item.px, b), 8.0f, 0.01f) << dir.transpose();
    // Its centre lies in that direction from the item.
    const Eigen::Vector2f c(0.5f * (b.x0 + b.x1), 0.5f * (b.y0 + b.y1));
    EXPECT_NEAR((c - item.px).normalized().dot(dir), 1.0f, 1e-4f) << dir.transpose();
  }
  // Straight above: the box's bottom edge 8 px over the point, centred on it.
  const Box2 up = moved(box, besideShift(box, item, {0, -1}, 3.0f));
  EXPECT_NEAR(up.y1, 192.0f, 0.01f);
  EXPECT_NEAR(0.5f * (up.x0 + up.x1), 100.0f, 0.01f);
}

TEST(BesideShift, GivesEveryDirectionForEveryGapGapsOuter) {
  const Box2 box{0, 0, 30, 16};
  const std::vector<Eigen::Vector2f> dirs = {{0, -1}, {0, 1}, {1, 0}};
  const auto shifts = besideShifts(box, {{50, 50}, 2.0f}, dirs, {1.0f, 6.0f});
  ASSERT_EQ(shifts.size(), 6u);
  for (std::size_t g = 0; g < 2; ++g)
    for (std::size_t d = 0; d < 3; ++d)
      EXPECT_EQ(shifts[g * 3 + d], besideShift(box, {{50, 50}, 2.0f}, dirs[d], g ? 6.0f : 1.0f));
}

}  // namespace
}  // namespace kinviz::render
