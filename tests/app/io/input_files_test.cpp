#include "app/io/input_files.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "app/io/atomic_file.hpp"
#include "app/io/png.hpp"
#include "tests/temp_dir.hpp"

namespace kinviz {
namespace {

std::string contents(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A file read as an input (here by readPng, as compare reads its images) is never replaced by
// an AtomicFile, under any name of it; other files are written as usual.
TEST(InputFiles, AnInputIsNeverWrittenOver) {
  test_support::TempDir dir;
  const auto input = dir.path() / "a.png";
  render::Image image;
  image.width = 2;
  image.height = 1;
  image.rgba = {255, 0, 0, 255, 0, 255, 0, 255};
  writePng(input, image);
  const std::string before = contents(input);
  EXPECT_FALSE(isInputFile(input));
  readPng(input);
  EXPECT_TRUE(isInputFile(input));
  std::filesystem::create_symlink(input, dir.path() / "link.png");
  std::filesystem::create_hard_link(input, dir.path() / "hard.png");
  for (const char* name : {"a.png", "link.png", "hard.png"}) {
    SCOPED_TRACE(name);
    try {
      writePng(dir.path() / name, image);
      ADD_FAILURE() << "an input was written over";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("is an input of this command, not replaced"),
                std::string::npos)
          << e.what();
    }
    EXPECT_EQ(contents(input), before);
  }
  EXPECT_EQ(dir.fileCount(), 3u);  // no temporary left behind
  writePng(dir.path() / "other.png", image);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "other.png"));
  EXPECT_FALSE(isInputFile(dir.path() / "other.png"));
}

}  // namespace
}  // namespace kinviz
