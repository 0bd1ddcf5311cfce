#include "app/cli/frame_count.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace kinviz {
namespace {

TEST(AnimationFrameCount, FloorOfDurationTimesFpsForgivingRounding) {
  EXPECT_EQ(animationFrameCount(2.0, 30.0), 60);
  EXPECT_EQ(animationFrameCount(0.1 * 3, 10.0), 3);  // 2.9999999999999996
  EXPECT_EQ(animationFrameCount(0.01, 30.0), 1);     // at least one frame
  EXPECT_EQ(animationFrameCount(kMaxDuration, 1.0), kMaxFrames);
}

TEST(AnimationFrameCount, HugeOrInvalidInputsGiveNoCountInsteadOfOverflowing) {
  EXPECT_EQ(animationFrameCount(4.0, 1e9), std::nullopt);
  EXPECT_EQ(animationFrameCount(1e308, 30.0), std::nullopt);
  EXPECT_EQ(animationFrameCount(1e308, 1e308), std::nullopt);  // inf
  EXPECT_EQ(animationFrameCount(std::numeric_limits<double>::infinity(), 1.0), std::nullopt);
  EXPECT_EQ(animationFrameCount(std::numeric_limits<double>::quiet_NaN(), 1.0), std::nullopt);
  EXPECT_EQ(animationFrameCount(0.0, 30.0), std::nullopt);
  EXPECT_EQ(animationFrameCount(2.0, -1.0), std::nullopt);
  EXPECT_EQ(animationFrameCount(double(kMaxFrames) + 1.0, 1.0), std::nullopt);
}

}  // namespace
}  // namespace kinviz
