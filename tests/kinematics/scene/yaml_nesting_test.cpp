#include "kinematics/scene/yaml_nesting.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace kinviz {
namespace {

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

TEST(YamlNesting, FlowAndBlockLevelsAreCounted) {
  EXPECT_EQ(findExcessNesting("a: " + repeat("[", 10) + repeat("]", 10), 11), std::nullopt);
  const auto flow = findExcessNesting("a: " + repeat("[", 10), 8);
  ASSERT_TRUE(flow);
  EXPECT_EQ(flow->line, 1);
  EXPECT_EQ(flow->column, 11);  // the 8th '[' (the mapping is the first level)
  const auto compact = findExcessNesting(repeat("- ", 100) + "x", 10);
  ASSERT_TRUE(compact);
  EXPECT_EQ(compact->column, 21);  // the 11th "-"
  std::string indented;
  for (int i = 0; i < 20; ++i) indented += std::string(std::size_t(2 * i), ' ') + "k:\n";
  EXPECT_EQ(findExcessNesting(indented, 20), std::nullopt);
  ASSERT_TRUE(findExcessNesting(indented, 19));
  EXPECT_EQ(findExcessNesting(indented, 19)->line, 20);
}

TEST(YamlNesting, QuotesCommentsAndBlockScalarsAreText) {
  const std::string brackets = repeat("[", 50);
  EXPECT_EQ(findExcessNesting("a: '" + brackets + "'\nb: \"" + brackets + "\"\n", 5), std::nullopt);
  EXPECT_EQ(findExcessNesting("a: 1  # " + brackets + "\n", 5), std::nullopt);
  EXPECT_EQ(findExcessNesting("d: |\n  " + brackets + "\n  more\ne: 1\n", 5), std::nullopt);
  // An apostrophe inside plain text opens no quote.
  EXPECT_TRUE(findExcessNesting("d: it's [[[[[[\n", 5));
}

TEST(YamlNesting, BuiltInScenesAreFarBelowTheLimit) {
  for (const char* name : {"two_link", "four_bar", "spatial_arm", "legged_walker", "quadrotor"}) {
    std::ifstream in(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(findExcessNesting(ss.str(), 12), std::nullopt) << name;
  }
}

TEST(YamlNesting, ClampToText) {
  EXPECT_EQ(clampToText("&", {1, 2}).column, 1);
  EXPECT_EQ(clampToText("ab\ncd\n", {5, 1}).line, 2);
  EXPECT_EQ(clampToText("ab\ncd\n", {1, 9}).column, 2);
  EXPECT_EQ(clampToText("", {3, 3}).line, 1);
  EXPECT_EQ(clampToText("", {3, 3}).column, 1);
  EXPECT_EQ(clampToText("abc\n", {1, 2}).column, 2);
}

}  // namespace
}  // namespace kinviz
