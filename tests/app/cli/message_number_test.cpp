// Numbers in the command line's messages: six significant digits, no trailing zeros.
#include "app/cli/message_number.hpp"

#include <gtest/gtest.h>

namespace kinviz {
namespace {

TEST(MessageNumber, SixSignificantDigitsWithoutTrailingZeros) {
  EXPECT_EQ(messageNumber(0.5), "0.5");
  EXPECT_EQ(messageNumber(2.0), "2");
  EXPECT_EQ(messageNumber(-1.25), "-1.25");
  EXPECT_EQ(messageNumber(1.0 / 3.0), "0.333333");
  EXPECT_EQ(messageNumber(1e6), "1e+06");
  EXPECT_EQ(messageNumber(123456.7), "123457");
}

}  // namespace
}  // namespace kinviz
