#pragma once
// A path as messages show it: as it is up to 80 bytes, longer ones with the middle elided
// ("first 40 bytes...last 30 bytes (N bytes)"), so a 5,000-byte path gives a one-line message.

#include <string>

namespace kinviz {

/// The path for a message (see the file comment).
std::string shortPath(const std::string& path);

}  // namespace kinviz
