// Numbers in the command line's messages: exact, whole numbers in full, others in the shortest
// digits that read back as the number.
#include "app/cli/message_number.hpp"

#include <gtest/gtest.h>

namespace kinviz {
namespace {

TEST(MessageNumber, ExactWithoutTrailingZeros) {
  EXPECT_EQ(messageNumber(0.5), "0.5");
  EXPECT_EQ(messageNumber(2.0), "2");
  EXPECT_EQ(messageNumber(-1.25), "-1.25");
  EXPECT_EQ(messageNumber(-0.0), "0");
  EXPECT_EQ(messageNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(messageNumber(1e6), "1000000");
  EXPECT_EQ(messageNumber(10000001.0), "10000001");
  EXPECT_EQ(messageNumber(123456.7), "123456.7");
  EXPECT_EQ(messageNumber(1000.001), "1000.001");
  EXPECT_EQ(messageNumber(1e300), "1e+300");
  EXPECT_EQ(messageNumber(0.1 + 0.2), "0.30000000000000004");
}

}  // namespace
}  // namespace kinviz
