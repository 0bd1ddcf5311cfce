#include "app/cli/short_path.hpp"

#include <gtest/gtest.h>

#include <string>

namespace kinviz {
namespace {

TEST(ShortPath, ShortPathsStayAsTheyAre) {
  EXPECT_EQ(shortPath("out/figure.png"), "out/figure.png");
  const std::string eighty(80, 'a');
  EXPECT_EQ(shortPath(eighty), eighty);
}

TEST(ShortPath, LongPathsLoseTheirMiddle) {
  const std::string path = "/tmp/" + std::string(4990, 'a') + "x.png";
  ASSERT_EQ(path.size(), 5000u);
  const std::string s = shortPath(path);
  EXPECT_LT(s.size(), 100u);
  EXPECT_EQ(s.substr(0, 40), path.substr(0, 40));
  EXPECT_NE(s.find("...aaaaaaaaaaaaaaaaaaaaaaaaax.png (5000 bytes)"), std::string::npos) << s;
}

}  // namespace
}  // namespace kinviz
