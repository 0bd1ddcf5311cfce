#include "app/io/atomic_file.hpp"
#include "tests/temp_dir.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace kinviz {
namespace {

namespace fs = std::filesystem;

using kinviz::test_support::TempDir;

TEST(AtomicFile, CommitWritesContentAndLeavesOnlyTheFile) {
  TempDir dir;
  const std::uint8_t b[4] = {1, 2, 3, 4};
  writeFileAtomic(dir.path() / "a.bin", b);
  std::ifstream in(dir.path() / "a.bin", std::ios::binary);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, std::string("\x01\x02\x03\x04"));
  EXPECT_EQ(dir.fileCount(), 1u);
}

TEST(AtomicFile, UnwritableFolderNamesFileAndReason) {
  TempDir dir;
  const std::uint8_t b[1] = {0};
  try {
    writeFileAtomic(dir.path() / "missing" / "a.bin", b);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("a.bin: cannot create file in folder"), std::string::npos) << msg;
    EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;
  }
  EXPECT_EQ(dir.fileCount(), 0u);
}

TEST(AtomicFile, UncommittedFileLeavesNothing) {
  TempDir dir;
  {
    AtomicFile f(dir.path() / "x.bin");
    const std::uint8_t b[3] = {1, 2, 3};
    f.write(b);
    EXPECT_TRUE(fs::exists(f.temporaryPath()));
    EXPECT_FALSE(fs::exists(f.path()));
  }
  EXPECT_EQ(dir.fileCount(), 0u);
}

TEST(AtomicFile, DeviceIsWrittenInPlaceAndItsErrorReported) {
  // /dev/full: every write fails with ENOSPC; the device must stay a device (not be replaced
  // by a regular file, as a rename would do when running as root).
  const std::uint8_t b[3] = {1, 2, 3};
  try {
    writeFileAtomic("/dev/full", b);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/full: cannot write: No space left on device");
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  writeFileAtomic("/dev/null", b);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(AtomicFile, FifoWithoutReaderFailsAtOnceAndFolderIsRefused) {
  TempDir dir;
  const fs::path fifo = dir.path() / "pipe.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::uint8_t b[1] = {0};
  try {
    writeFileAtomic(fifo, b);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("no process reads the FIFO"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_fifo(fifo));
  fs::create_directory(dir.path() / "folder.png");
  try {
    writeFileAtomic(dir.path() / "folder.png", b);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("folder.png: is a folder, not a regular file"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_directory(dir.path() / "folder.png"));
  EXPECT_EQ(dir.fileCount(), 2u);  // no temporary left
}

TEST(AtomicFile, RenameNeverReplacesANonRegularFile) {
  TempDir dir;
  const std::uint8_t b[1] = {0};
  writeFileAtomic(dir.path() / "a.bin", b);
  EXPECT_THROW(renameAtomic(dir.path() / "a.bin", "/dev/null"), IoError);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_TRUE(fs::exists(dir.path() / "a.bin"));
}

TEST(AtomicFile, TemporaryNamesAreUniqueAndInSameFolder) {
  const fs::path a = temporaryPathFor("out/frame.png");
  const fs::path b = temporaryPathFor("out/frame.png");
  EXPECT_NE(a, b);
  EXPECT_EQ(a.parent_path(), fs::path("out"));
  EXPECT_EQ(a.extension(), ".png");
  EXPECT_EQ(a.filename().string().front(), '.');
}

}  // namespace
}  // namespace kinviz
