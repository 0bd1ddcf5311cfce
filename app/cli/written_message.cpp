#include "app/cli/written_message.hpp"

#include <cstdio>

#include "app/cli/short_path.hpp"
#include "app/io/atomic_file.hpp"

namespace kinviz {

void reportWritten(const std::string& path, const std::string& detail) {
  std::FILE* to = isStandardOutput(path) ? stderr : stdout;
  std::fprintf(to, "kinviz: wrote %s %s\n", shortPath(path).c_str(), detail.c_str());
  std::fflush(to);
}

std::string pixelsAtDpi(int width, int height, double dpi) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%dx%d px at %g dpi)", width, height, dpi);
  return buf;
}

}  // namespace kinviz
