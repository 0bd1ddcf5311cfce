#include "app/cli/args.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace kinviz {
namespace {

std::string usageError(Args& args, const std::vector<std::string>& words) {
  try {
    args.parse(words);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

Args renderLike() {
  Args args("kinviz render SCENE");
  args.option("o", "output").option("fps", "frames per second").option("tol", "tolerance");
  return args;
}

TEST(ParseDecimal, AcceptsPlainDecimalNumbersOnly) {
  EXPECT_EQ(parseDecimal("12"), 12.0);
  EXPECT_EQ(parseDecimal("-0.5"), -0.5);
  EXPECT_EQ(parseDecimal("+2"), 2.0);
  EXPECT_EQ(parseDecimal(".5"), 0.5);
  EXPECT_EQ(parseDecimal("5."), 5.0);
  EXPECT_EQ(parseDecimal("1e-3"), 1e-3);
  EXPECT_EQ(parseDecimal("2E+2"), 200.0);
  for (const char* bad : {"", "0x10", "0X1p4", "inf", "-inf", "nan", " 1", "1 ", "1e", "1e+", "e5",
                          ".", "-", "1.2.3", "1,5", "5s", "1e400", "--1", "+-1"}) {
    EXPECT_EQ(parseDecimal(bad), std::nullopt) << "'" << bad << "'";
  }
}

TEST(Args, NumberOptionsRejectHexadecimalAndNameTheOption) {
  Args args = renderLike();
  args.parse({"--tol", "0x10"});
  try {
    args.number("tol");
    FAIL() << "0x10 accepted";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "option --tol: '0x10' is not a number, expected a decimal number such as 2, 0.5 "
              "or 1e-3");
  }
}

TEST(Args, NumberRangeNamesTheOptionAndTheLimit) {
  Args args = renderLike();
  args.parse({"--fps", "1e9"});
  try {
    args.number("fps", 0.0, 1000.0, true);
    FAIL() << "1e9 accepted";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "option --fps: 1e9 is out of range, expected a number in (0, 1000] (see "
              "docs/limits.md)");
  }
  Args zero = renderLike();
  zero.parse({"--fps", "0"});
  EXPECT_THROW(zero.number("fps", 0.0, 1000.0, true), UsageError);
  Args ok = renderLike();
  ok.parse({"--fps", "1000"});
  EXPECT_EQ(ok.number("fps", 0.0, 1000.0, true), 1000.0);
}

TEST(Args, OptionKindTellsHowEachDeclaredOptionIsGiven) {
  Args args("kinviz test");
  args.option("size", "").option("set", "", true).flag("hud", "").flagWithNumber("crop", "");
  ASSERT_TRUE(args.optionKind("size"));
  EXPECT_TRUE(args.optionKind("size")->takes_value);
  EXPECT_FALSE(args.optionKind("size")->repeatable);
  EXPECT_TRUE(args.optionKind("set")->repeatable);
  EXPECT_FALSE(args.optionKind("hud")->takes_value);
  EXPECT_TRUE(args.optionKind("crop")->optional_number);
  EXPECT_FALSE(args.optionKind("sise"));
  EXPECT_EQ(args.optionNames(), (std::vector<std::string>{"size", "set", "hud", "crop"}));
}

TEST(Args, MissingValueIsSpelledAsTheOptionIsWritten) {
  Args a = renderLike();
  EXPECT_EQ(usageError(a, {"-o"}), "option -o needs a value");
  Args b = renderLike();
  EXPECT_EQ(usageError(b, {"--fps"}), "option --fps needs a value");
}

TEST(Args, UnknownOptionSuggestsOnlyCloseMatchesSpelledAsOptions) {
  Args a = renderLike();
  EXPECT_EQ(usageError(a, {"--nope"}), "unknown option '--nope'");
  Args b = renderLike();
  EXPECT_EQ(usageError(b, {"--fsp", "3"}), "unknown option '--fsp' (did you mean '--fps'?)");
  Args c = renderLike();
  EXPECT_EQ(usageError(c, {"--tool", "1"}), "unknown option '--tool' (did you mean '--tol'?)");
}

TEST(Args, WholeNumbersAreStrict) {
  Args args("kinviz render SCENE");
  args.option("samples", "MSAA samples");
  args.parse({"--samples", "0x4"});
  EXPECT_THROW(args.integer("samples"), UsageError);
}

}  // namespace
}  // namespace kinviz
