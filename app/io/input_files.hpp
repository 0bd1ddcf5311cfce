#pragma once
// The files a command has read (its scene, the PNGs it compares): AtomicFile refuses to write
// over any of them, so no command ever replaces one of its own inputs, whatever option names
// the output. Commands also check their output names against their inputs before any work
// (app/cli/output_path.hpp: checkNotAnInput), which makes the mistake a usage error; this
// registry is the backstop for every path that check does not see.

#include <filesystem>

namespace kinviz {

/// Records the regular file at `path` (by device and inode, so any other name of the same file,
/// a hard or symbolic link, matches too) as an input of this process. A path that cannot be
/// stat'ed is ignored.
void noteInputFile(const std::filesystem::path& path);

/// Whether `path` names a file recorded by noteInputFile().
bool isInputFile(const std::filesystem::path& path);

/// Forgets every recorded input: for a process that runs one command after another (the fuzz
/// driver), whose next command's outputs may reuse the inode of a removed earlier input.
void forgetInputFiles();

}  // namespace kinviz
