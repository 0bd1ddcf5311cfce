#include "app/cli/time_list.hpp"

#include <gtest/gtest.h>

#include "app/cli/args.hpp"

namespace kinviz {
namespace {

std::string usageError(const std::string& text) {
  try {
    parseTimeList(text, "times");
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(TimeList, RangeIncludesBothEndsWithoutAccumulatedError) {
  EXPECT_EQ(parseTimeList("0:1:0.25", "times"), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  const std::vector<double> t = parseTimeList("0:1:0.1", "times");
  ASSERT_EQ(t.size(), 11u);
  EXPECT_EQ(t[3], 3 * 0.1);  // A + k STEP, not a running sum
  EXPECT_EQ(t.back(), 1.0);
  EXPECT_EQ(parseTimeList("2:2:0.5", "times"), (std::vector<double>{2}));
  EXPECT_EQ(parseTimeList("0:1:0.3", "times").size(), 4u);  // 0 .. 0.9, 1 is off the grid
}

TEST(TimeList, ListKeepsTheGivenOrder) {
  EXPECT_EQ(parseTimeList("1,0.5,2e-1", "times"), (std::vector<double>{1, 0.5, 0.2}));
  EXPECT_EQ(parseTimeList("3", "times"), (std::vector<double>{3}));
}

TEST(TimeList, BadInputNamesTheOptionAndWhatIsExpected) {
  EXPECT_NE(usageError("0:1:0").find("option --times: step 0 is not positive"), std::string::npos);
  EXPECT_NE(usageError("0:1:-1").find("not positive"), std::string::npos);
  EXPECT_NE(usageError("2:1:0.1").find("end 1 is before start 2"), std::string::npos);
  EXPECT_NE(usageError("0:1").find("expected A:B:STEP"), std::string::npos);
  EXPECT_NE(usageError("0:x:1").find("end 'x' is not a number"), std::string::npos);
  EXPECT_NE(usageError("0,,1").find("option --times:"), std::string::npos);
  EXPECT_NE(usageError("0,1,").find("empty time"), std::string::npos);
  EXPECT_NE(usageError("0:1:inf").find("not a number"), std::string::npos);
  EXPECT_NE(usageError("0:1e9:1e-3").find("limit of 10000000"), std::string::npos);
}

TEST(TimeList, EvenTimesEndExactlyAtTheEnd) {
  const std::vector<double> t = evenTimes(0.0, 0.3, 4);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_EQ(t.back(), 0.3);
  EXPECT_DOUBLE_EQ(t[1], 0.1);
}

}  // namespace
}  // namespace kinviz
