#include "app/commands/compare_command.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/io/png.hpp"

namespace kinviz {
namespace {

namespace fs = std::filesystem;

class CompareCommand : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("kinviz_compare_test_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    render::Image white(40, 30);
    for (auto& v : white.rgba) v = 255;
    render::Image line = white;
    for (int x = 5; x < 35; ++x) {
      std::uint8_t* p = line.pixel(x, 15);
      p[0] = p[1] = p[2] = 0;
    }
    writePng(path("white.png"), white);
    writePng(path("white2.png"), white);
    writePng(path("line.png"), line);
    writePng(path("small.png"), render::Image(10, 10));
    std::ofstream(path("text.png")) << "definitely not a png";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  int run(std::vector<std::string> args) {
    out_.str("");
    err_.str("");
    return runCompare(args, out_, err_);
  }

  fs::path dir_;
  std::ostringstream out_, err_;
};

TEST_F(CompareCommand, IdenticalImagesExitZeroAndPrintAllFigures) {
  EXPECT_EQ(run({path("white.png"), path("white2.png")}), 0);
  const std::string s = out_.str();
  EXPECT_NE(s.find("  rms        0.0000"), std::string::npos) << s;
  EXPECT_NE(s.find("  max        0"), std::string::npos) << s;
  EXPECT_NE(s.find("* perceptual 0 of 1200 pixels"), std::string::npos) << s;
  EXPECT_EQ(err_.str(), "");
}

TEST_F(CompareCommand, DifferentImagesExitOne) {
  EXPECT_EQ(run({path("white.png"), path("line.png")}), 1);
  EXPECT_NE(out_.str().find("* perceptual 30 of 1200"), std::string::npos) << out_.str();
  EXPECT_EQ(run({path("white.png"), path("line.png"), "--metric", "max"}), 1);
  EXPECT_NE(out_.str().find("* max        255"), std::string::npos) << out_.str();
  // Within a generous tolerance on another metric.
  EXPECT_EQ(run({path("white.png"), path("line.png"), "--metric", "rms", "--tol", "100"}), 0);
  EXPECT_EQ(run({"--tol", "30", path("white.png"), path("line.png")}), 0);
  EXPECT_EQ(run({"--tol", "29", path("white.png"), path("line.png")}), 1);
}

TEST_F(CompareCommand, SizeMismatchExitsOne) {
  EXPECT_EQ(run({path("white.png"), path("small.png"), "--tol", "1e9"}), 1);
  EXPECT_NE(out_.str().find("size mismatch: expected 40x30, actual 10x10"), std::string::npos);
}

TEST_F(CompareCommand, BadInputExitsTwo) {
  EXPECT_EQ(run({path("white.png"), path("line.png"), "--frobnicate"}), 2);
  EXPECT_NE(err_.str().find("unknown option '--frobnicate'"), std::string::npos);
  EXPECT_NE(err_.str().find("(kinviz compare --help shows the usage)\n"), std::string::npos);
  EXPECT_EQ(err_.str().find("usage:"), std::string::npos) << "one line, no usage";
  EXPECT_EQ(run({path("white.png"), path("text.png")}), 2);
  EXPECT_EQ(err_.str(), "kinviz compare: " + path("text.png") + ": not a PNG file\n");
  EXPECT_EQ(run({path("white.png"), path("nope.png")}), 2);
  EXPECT_NE(err_.str().find("nope.png: cannot read: No such file or directory"), std::string::npos);
  EXPECT_EQ(run({path("white.png")}), 2);
  EXPECT_EQ(run({path("white.png"), path("line.png"), "--metric", "mse"}), 2);
  EXPECT_NE(err_.str().find("unknown metric 'mse'"), std::string::npos);
  EXPECT_EQ(run({path("white.png"), path("line.png"), "--tol", "abc"}), 2);
  EXPECT_EQ(run({path("white.png"), path("line.png"), "--tol", "-1"}), 2);
  EXPECT_EQ(run({path("white.png"), path("line.png"), "--tol"}), 2);
  EXPECT_NE(err_.str().find("option --tol needs a value"), std::string::npos);
}

TEST_F(CompareCommand, HelpDocumentsDefaults) {
  EXPECT_EQ(run({"--help"}), 0);
  EXPECT_NE(out_.str().find("usage: kinviz compare"), std::string::npos);
  EXPECT_NE(out_.str().find("[default 0]"), std::string::npos);
  EXPECT_NE(out_.str().find("perceptual"), std::string::npos);
}

TEST_F(CompareCommand, DiffImageIsWritten) {
  EXPECT_EQ(run({path("white.png"), path("line.png"), "--diff", path("diff.png")}), 1);
  const render::Image diff = readPng(path("diff.png"));
  ASSERT_EQ(diff.width, 40);
  const std::uint8_t* p = diff.pixel(10, 15);
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 0);
  EXPECT_EQ(p[2], 0);
  // An unwritable diff destination is a system failure: exit 1 with the reason.
  EXPECT_EQ(run({path("white.png"), path("white2.png"), "--diff", path("no/dir/diff.png")}), 1);
  EXPECT_NE(err_.str().find("No such file or directory"), std::string::npos) << err_.str();
}

}  // namespace
}  // namespace kinviz
