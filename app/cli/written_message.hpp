#pragma once
// The "kinviz: wrote FILE (...)" status line of figure and plot. It goes to stdout, except when
// the file written is stdout itself (-o /dev/stdout, /dev/fd/1, or a path that names the same
// pipe or file as descriptor 1): then to stderr, so the image on stdout stays intact.

#include <string>

namespace kinviz {

/// Prints "kinviz: wrote PATH DETAIL" (DETAIL e.g. "(800x600)") to stdout, or to stderr when
/// the path is standard output.
void reportWritten(const std::string& path, const std::string& detail);

/// "(WxH px at D dpi)", the detail of a vector figure.
std::string pixelsAtDpi(int width, int height, double dpi);

}  // namespace kinviz
