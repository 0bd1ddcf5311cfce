#include "kinematics/motion/did_you_mean.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace kinviz {
namespace {

TEST(DidYouMean, SuggestsOnlyNamesWithinTheTypoDistance) {
  const std::vector<std::string> options = {"o", "fps", "duration", "frames", "size"};
  EXPECT_EQ(closestName("fsp", options), "fps");           // a transposition
  EXPECT_EQ(closestName("duraton", options), "duration");  // a deletion
  EXPECT_EQ(closestName("frame", options), "frames");
  // Distance 3 from "o" (and from everything else), one more than the limit of 2 for a
  // four-letter name: no suggestion.
  EXPECT_EQ(closestName("nope", options), std::nullopt);
  EXPECT_EQ(closestName("sizes2", options), "size");  // distance 2 for a long name
  EXPECT_EQ(closestName("fpsxyz", options), std::nullopt);
  EXPECT_EQ(didYouMean("fsp", options), " (did you mean 'fps'?)");
  EXPECT_EQ(didYouMean("nope", options), "");
}

TEST(DidYouMean, VeryLongNamesAreCheap) {
  // Candidates whose length differs by more than the limit are skipped without building the
  // (name x candidate) table, which for a 100,000-byte key would take 2.4 MB and 1e6 steps each.
  const std::string name(100000, 'x');
  EXPECT_EQ(closestName(name, {"frames", "fps", "duration"}), std::nullopt);
}

}  // namespace
}  // namespace kinviz
