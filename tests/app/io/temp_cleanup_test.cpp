#include "app/io/temp_cleanup.hpp"
#include "tests/temp_dir.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/io/atomic_file.hpp"

namespace kinviz {
namespace {

TEST(TempCleanup, RegisterAndUnregisterCountSlots) {
  const std::size_t before = registeredTemporaryFiles();
  const int a = registerTemporaryFile("/nonexistent/.a.tmp");
  const int b = registerTemporaryFile("/nonexistent/.b.tmp");
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  EXPECT_NE(a, b);
  EXPECT_EQ(registeredTemporaryFiles(), before + 2);
  unregisterTemporaryFile(a);
  unregisterTemporaryFile(b);
  unregisterTemporaryFile(-1);
  EXPECT_EQ(registeredTemporaryFiles(), before);
  EXPECT_EQ(registerTemporaryFile(std::string(5000, 'x').c_str()), -1);
}

// A child process opens an AtomicFile, writes into its temporary and is stopped by `sig` before
// committing: the temporary must be gone and the child must have died of that signal.
void expectTemporaryRemovedOn(int sig) {
  test_support::TempDir dir;
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    installTemporaryFileCleanup();
    AtomicFile file(dir.path() / "frame.png");
    const std::uint8_t bytes[3] = {1, 2, 3};
    file.write(bytes);
    if (!std::filesystem::exists(file.temporaryPath())) ::_exit(3);
    ::raise(sig);
    ::_exit(4);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), sig);
  EXPECT_EQ(dir.fileCount(), 0u) << "temporary left behind after signal " << sig;
}

TEST(TempCleanup, SigintAndSigtermRemoveTheTemporaries) {
  expectTemporaryRemovedOn(SIGINT);
  expectTemporaryRemovedOn(SIGTERM);
}

TEST(TempCleanup, FileSizeLimitIsAnErrorNotADeath) {
  test_support::TempDir dir;
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    installTemporaryFileCleanup();
    struct rlimit limit {
      4096, 4096
    };
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const std::vector<std::uint8_t> bytes(100000, 7);
    try {
      writeFileAtomic(dir.path() / "big.bin", bytes);
    } catch (const IoError& e) {
      const std::string m = e.what();
      ::_exit(m.find("big.bin: cannot write: File too large") != std::string::npos ? 0 : 5);
    }
    ::_exit(6);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(dir.fileCount(), 0u);
}

}  // namespace
}  // namespace kinviz
