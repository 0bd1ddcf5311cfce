#pragma once
// Output paths given on the command line, checked before any work is done: a path that can
// never be written (empty, a name longer than the file system allows, an existing folder where
// a file is wanted) is a usage error (exit status 2), not a failure after rendering.

#include <string>

namespace kinviz {

/// Checks the file path given to `option` (e.g. "o", "video", "diff"): not empty, every name
/// at most NAME_MAX (255) bytes, the whole at most PATH_MAX (4096) bytes, not an existing
/// folder, block device or socket. Throws UsageError "option -o: ...".
void checkOutputFile(const std::string& path, const std::string& option);

/// The same for an output folder: not empty, lengths as above, not an existing non-folder.
void checkOutputFolder(const std::string& path, const std::string& option);

}  // namespace kinviz
