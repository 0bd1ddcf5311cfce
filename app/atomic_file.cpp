#include "app/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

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

}  // namespace

std::string ioErrorMessage(const std::filesystem::path& path, const std::string& what, int err) {
  return path.string() + ": " + what + ": " + std::strerror(err);
}

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
  const unsigned long n = g_tempCounter.fetch_add(1);
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(n);
  name += path.extension().string();
  return path.parent_path() / name;
}

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), tempPath_(temporaryPathFor(path_)) {
  fd_ = ::open(tempPath_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw IoError(ioErrorMessage(
        path_, "cannot create file in folder '" + folderOf(path_).string() + "'", errno));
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
}

void AtomicFile::write(std::span<const std::uint8_t> bytes) {
  if (fd_ < 0) throw IoError(path_.string() + ": write after commit or failure");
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

void AtomicFile::commit() {
  if (fd_ < 0) throw IoError(path_.string() + ": commit after failure");
  if (::fsync(fd_) != 0) {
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
  if (::rename(tempPath_.c_str(), path_.c_str()) != 0) {
    int err = errno;
    discard();
    throw IoError(ioErrorMessage(path_, "cannot rename temporary file into place", err));
  }
  committed_ = true;
  syncFolder(folderOf(path_), path_);
}

void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit();
}

void renameAtomic(const std::filesystem::path& from, const std::filesystem::path& to) {
  if (::rename(from.c_str(), to.c_str()) != 0) {
    throw IoError(ioErrorMessage(to, "cannot rename temporary file into place", errno));
  }
  syncFolder(folderOf(to), to);
}

}  // namespace kinviz
