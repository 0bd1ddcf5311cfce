#include "app/io/atomic_file.hpp"
#include "app/cli/short_path.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "app/io/input_files.hpp"
#include "app/io/temp_cleanup.hpp"

namespace kinviz {

namespace {

std::atomic<unsigned long> g_tempCounter{0};

std::filesystem::path folderOf(const std::filesystem::path& path) {
  std::filesystem::path dir = path.parent_path();
  return dir.empty() ? std::filesystem::path(".") : dir;
}

// Flushes the folder entry so that a completed rename survives a crash; errors are ignored on
// file systems that do not support fsync on folders (EINVAL).
void syncFolder(const std::filesystem::path& dir, const std::filesystem::path& forPath) {
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  int rc = ::fsync(fd);
  int err = errno;
  ::close(fd);
  if (rc != 0 && err != EINVAL && err != EROFS) {
    throw IoError(ioErrorMessage(forPath, "cannot sync folder", err));
  }
}

// What a non-regular file is, for messages.
const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

void checkReplaceable(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return;
  throw IoError(shortPath(path.string()) + ": is " + kindOf(st.st_mode) +
                ", not a regular file: not replaced");
}

bool isStandardOutput(const std::filesystem::path& path) {
  struct stat file {};
  struct stat out {};
  if (::fstat(STDOUT_FILENO, &out) != 0 || ::stat(path.c_str(), &file) != 0) return false;
  return file.st_dev == out.st_dev && file.st_ino == out.st_ino;
}

std::string ioErrorMessage(const std::filesystem::path& path, const std::string& what, int err) {
  return shortPath(path.string()) + ": " + what + ": " + std::strerror(err);
}

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
  const unsigned long n = g_tempCounter.fetch_add(1);
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(n);
  name += path.extension().string();
  return path.parent_path() / name;
}

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
  if (isStandardOutput(path_)) {  // in place, at stdout's own offset (a pipe, `>` or `>>`)
    std::fflush(stdout);
    fd_ = ::dup(STDOUT_FILENO);
    if (fd_ < 0) throw IoError(ioErrorMessage(path_, "cannot write to standard output", errno));
    return;
  }
  if (isInputFile(path_))
    throw IoError(shortPath(path_.string()) +
                  ": is an input of this command, not replaced; expected another output name");
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (!S_ISCHR(st.st_mode) && !S_ISFIFO(st.st_mode)) checkReplaceable(path_);
    // Written in place: O_NONBLOCK makes opening a FIFO without a reader fail (ENXIO) instead
    // of waiting for one.
    fd_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) {
      const int err = errno;
      throw IoError(err == ENXIO
                        ? shortPath(path_.string()) + ": cannot write: no process reads the FIFO"
                        : ioErrorMessage(path_, "cannot open for writing", err));
    }
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
    return;
  }
  tempPath_ = temporaryPathFor(path_);
  cleanupSlot_ = registerTemporaryFile(tempPath_.c_str());
  fd_ = ::open(tempPath_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int err = errno;
    unregisterTemporaryFile(cleanupSlot_);
    cleanupSlot_ = -1;
    throw IoError(ioErrorMessage(
        path_, "cannot create file in folder '" + shortPath(folderOf(path_).string()) + "'", err));
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (!tempPath_.empty()) ::unlink(tempPath_.c_str());
  unregisterTemporaryFile(cleanupSlot_);
  cleanupSlot_ = -1;
}

void AtomicFile::write(std::span<const std::uint8_t> bytes) {
  if (fd_ < 0) throw IoError(shortPath(path_.string()) + ": write after commit or failure");
  const std::uint8_t* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      discard();
      throw IoError(ioErrorMessage(path_, "cannot write", err));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void AtomicFile::commit(Durability durability) {
  if (fd_ < 0) throw IoError(shortPath(path_.string()) + ": commit after failure");
  if (tempPath_.empty()) {  // a device or FIFO, written in place
    const int rc = ::close(fd_);
    fd_ = -1;
    if (rc != 0) throw IoError(ioErrorMessage(path_, "cannot close", errno));
    committed_ = true;
    return;
  }
  if (durability == Durability::Flushed && ::fsync(fd_) != 0) {
    int err = errno;
    discard();
    throw IoError(ioErrorMessage(path_, "cannot flush to disk", err));
  }
  int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) {
    int err = errno;
    discard();
    throw IoError(ioErrorMessage(path_, "cannot close", err));
  }
  try {
    checkReplaceable(path_);  // it may have become a folder or device meanwhile
  } catch (const IoError&) {
    discard();
    throw;
  }
  if (::rename(tempPath_.c_str(), path_.c_str()) != 0) {
    int err = errno;
    discard();
    throw IoError(ioErrorMessage(path_, "cannot rename temporary file into place", err));
  }
  unregisterTemporaryFile(cleanupSlot_);
  cleanupSlot_ = -1;
  committed_ = true;
  if (durability == Durability::Flushed) syncFolder(folderOf(path_), path_);
}

void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes,
                     Durability durability) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit(durability);
}

void renameAtomic(const std::filesystem::path& from, const std::filesystem::path& to) {
  checkReplaceable(to);
  if (::rename(from.c_str(), to.c_str()) != 0) {
    throw IoError(ioErrorMessage(to, "cannot rename temporary file into place", errno));
  }
  syncFolder(folderOf(to), to);
}

}  // namespace kinviz
