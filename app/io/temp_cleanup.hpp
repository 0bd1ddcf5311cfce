#pragma once
// Temporary files removed when the process is stopped by a signal: a fixed table of paths that
// an async-signal-safe handler unlinks on SIGINT, SIGTERM, SIGHUP and SIGQUIT before the signal
// takes its default action (so the exit status still says which signal it was). SIGXFSZ is
// ignored, so that writing past the file size limit fails with EFBIG and is reported like any
// other write error instead of killing the process.

#include <cstddef>

namespace kinviz {

/// Installs the signal handlers (once; later calls do nothing). The command line calls it first.
void installTemporaryFileCleanup();

/// Registers `path` for removal on a signal; returns a slot for unregisterTemporaryFile(), or
/// -1 when the path is too long or every slot is in use (the file is then not cleaned up).
/// Thread-safe.
int registerTemporaryFile(const char* path) noexcept;

/// Forgets the slot (before the temporary is renamed or removed). Thread-safe; -1 is ignored.
void unregisterTemporaryFile(int slot) noexcept;

/// How many temporary files are registered now (for tests).
std::size_t registeredTemporaryFiles() noexcept;

}  // namespace kinviz
