#include "app/cli/output_path.hpp"
#include "tests/temp_dir.hpp"

#include <gtest/gtest.h>

#include <string>

#include "app/cli/args.hpp"

namespace kinviz {
namespace {

std::string message(void (*check)(const std::string&, const std::string&), const std::string& p,
                    const std::string& option) {
  try {
    check(p, option);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(OutputPath, EmptyTooLongAndFolderAreUsageErrorsNamingTheOption) {
  test_support::TempDir dir;
  EXPECT_EQ(message(checkOutputFile, "", "o"),
            "option -o: the file name is empty, expected a path");
  const std::string longName = std::string(5000, 'a') + ".png";
  EXPECT_EQ(message(checkOutputFile, longName, "o").rfind("option -o: '", 0), 0u);
  EXPECT_NE(message(checkOutputFile, longName, "o").find("(5004 bytes)"), std::string::npos);
  EXPECT_NE(message(checkOutputFile, std::string(300, 'b') + ".png", "video")
                .find("option --video: the name '"),
            std::string::npos);
  EXPECT_NE(message(checkOutputFile, dir.path().string(), "diff").find("is a folder"),
            std::string::npos);
  EXPECT_EQ(message(checkOutputFile, (dir.path() / "new.png").string(), "o"), "(accepted)");
  EXPECT_EQ(message(checkOutputFile, "/dev/null", "o"), "(accepted)");  // written in place
}

TEST(OutputPath, FolderMustNotBeAFile) {
  test_support::TempDir dir;
  EXPECT_EQ(message(checkOutputFolder, dir.path().string(), "o"), "(accepted)");
  EXPECT_EQ(message(checkOutputFolder, (dir.path() / "new").string(), "o"), "(accepted)");
  EXPECT_NE(message(checkOutputFolder, "/dev/null", "o").find("is not a folder"),
            std::string::npos);
  EXPECT_NE(message(checkOutputFolder, "", "o").find("the folder name is empty"),
            std::string::npos);
}

}  // namespace
}  // namespace kinviz
