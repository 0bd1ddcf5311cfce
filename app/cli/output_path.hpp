#pragma once
// Output paths given on the command line, checked before any work is done: a path that can
// never be written (empty, a name longer than the file system allows, an existing folder where
// a file is wanted) is a usage error (exit status 2), not a failure after rendering.

#include <string>
#include <vector>

namespace kinviz {

/// Checks the file path given to `option` (e.g. "o", "video", "diff"): not empty, every name
/// at most NAME_MAX (255) bytes, the whole at most PATH_MAX (4096) bytes, not an existing
/// folder, block device or socket. Throws UsageError "option -o: ...".
void checkOutputFile(const std::string& path, const std::string& option);

/// The same for an output folder: not empty, lengths as above, not an existing non-folder, and
/// not a name ending in a video or picture extension (.gif, .mp4, .webm, .png, .svg, .pdf):
/// `-o clip.gif` would be a folder of PNG frames named like a video; the message points to
/// --video (or to `kinviz figure` for a picture).
void checkOutputFolder(const std::string& path, const std::string& option);

/// Throws UsageError "option -o: 'a.png' is also an input ..." when `path` names the same file
/// (same device and inode: any link counts) as one of `inputs`. Inputs that are no files (a
/// built-in example's name) are skipped. No command writes over its own input
/// (app/io/input_files.hpp keeps the same rule for every file written).
void checkNotAnInput(const std::string& path, const std::vector<std::string>& inputs,
                     const std::string& option);

}  // namespace kinviz
