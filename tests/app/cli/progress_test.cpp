#include "app/cli/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace kinviz {
namespace {

std::string readAll(std::FILE* f) {
  std::rewind(f);
  std::string s;
  int c;
  while ((c = std::fgetc(f)) != EOF) s.push_back(static_cast<char>(c));
  return s;
}

TEST(Progress, FormatShowsCountsRateAndTimeLeft) {
  EXPECT_EQ(formatProgress(25, 100, 5.0, 10), "[##........]  25/100  5.0 frames/s  0:15 left");
  EXPECT_EQ(formatProgress(0, 100, 0.0, 4), "[....]   0/100");
  EXPECT_EQ(formatProgress(100, 100, 50.0, 4), "[####] 100/100  2.0 frames/s  0:50 total");
  EXPECT_EQ(formatProgress(1, 7200, 1.0, 2), "[..]    1/7200  1.0 frames/s  1:59:59 left");
}

TEST(Progress, RedrawsAtMostTenTimesASecond) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(1000, f, true);
    const auto t0 = ProgressBar::Clock::now();
    // 1000 updates spread over one second: 1 ms apart.
    for (int i = 1; i <= 1000; ++i) bar.update(i, t0 + std::chrono::milliseconds(i));
    EXPECT_GE(bar.redraws(), 9);
    EXPECT_LE(bar.redraws(), 11);
    bar.finish();
  }
  const std::string text = readAll(f);
  std::fclose(f);
  EXPECT_NE(text.find("1000/1000"), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.front(), '\r');
}

TEST(Progress, QuietWhenNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(10, f);  // not stderr: never interactive
    for (int i = 1; i <= 10; ++i) bar.update(i);
    EXPECT_EQ(bar.redraws(), 0);
  }
  EXPECT_EQ(readAll(f), "");
  std::fclose(f);
}

}  // namespace
}  // namespace kinviz
