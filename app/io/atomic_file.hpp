#pragma once
// Atomic file output: write under a temporary name in the destination folder, flush it to disk,
// then rename it over the final name. A reader never sees a half-written file, and a failure
// (full disk, unwritable folder) leaves neither the final file nor the temporary behind; nor
// does a SIGINT/SIGTERM (app/io/temp_cleanup.hpp). A destination that exists and is not a regular
// file is never replaced: a character device or FIFO (/dev/stdout, /dev/null, a pipe) is
// written into directly, a folder, block device or socket is refused.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>

namespace kinviz {

/// A system failure (disk full, folder not writable, external tool missing or failing); the
/// message names the file or tool and the OS reason. The command line maps it to exit status 1.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Returns "PATH: WHAT: strerror(err)", the message format of every IoError about a file.
std::string ioErrorMessage(const std::filesystem::path& path, const std::string& what, int err);

/// Returns a fresh temporary name next to `path` (same folder, hidden, unique per process and
/// call, keeping the extension), e.g. "out/.frame_0001.png.tmp-1234-7.png".
std::filesystem::path temporaryPathFor(const std::filesystem::path& path);

/// Throws IoError naming `path` when it exists and is neither a regular file nor a link to one
/// ("is a folder", "is a block device, not a regular file: not replaced", ...).
void checkReplaceable(const std::filesystem::path& path);

/// Whether `path` names the file open as standard output (-o /dev/stdout, /dev/fd/1, or the
/// file or pipe stdout is redirected to). AtomicFile writes such a path through descriptor 1
/// (never renaming over /dev/stdout).
bool isStandardOutput(const std::filesystem::path& path);

/// Whether committing a file waits for its bytes to reach the disk.
enum class Durability {
  Flushed,  ///< fsync the file and its folder: the new file survives a crash of the machine
  /// Rename only: atomic for readers and on every error (never half-written), but a crash of
  /// the machine soon after may lose the new file. For outputs a command makes again in a
  /// moment (figures, frames), where an fsync on a loaded disk costs more than all the drawing.
  Replaced
};

/// A file being written atomically: bytes go to a temporary file in the destination folder;
/// commit() fsyncs (Durability::Flushed), closes and renames it to the final path. Destroying an
/// uncommitted AtomicFile removes the temporary. An existing character device or FIFO at `path` is
/// written directly instead (no temporary, no rename).
class AtomicFile {
 public:
  /// Creates the temporary next to `path`; throws IoError if the folder is not writable.
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends bytes to the temporary; throws IoError (e.g. disk full) naming the final path.
  void write(std::span<const std::uint8_t> bytes);
  /// Flushes to disk (Durability::Flushed), closes and renames onto the final path; throws
  /// IoError on any failure.
  void commit(Durability durability = Durability::Flushed);

  /// The final path.
  const std::filesystem::path& path() const { return path_; }
  /// The temporary path (exists until commit() or destruction); empty when writing directly.
  const std::filesystem::path& temporaryPath() const { return tempPath_; }

 private:
  void discard() noexcept;

  std::filesystem::path path_;
  std::filesystem::path tempPath_;
  int fd_ = -1;
  int cleanupSlot_ = -1;  // app/io/temp_cleanup.hpp
  bool committed_ = false;
};

/// Writes `bytes` to `path` atomically (see AtomicFile); throws IoError on failure.
void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes,
                     Durability durability = Durability::Flushed);

/// Renames `from` onto `to` and fsyncs the folder of `to`; throws IoError naming `to`.
void renameAtomic(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace kinviz
