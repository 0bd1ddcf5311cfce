#include "app/cli/short_path.hpp"

namespace kinviz {

std::string shortPath(const std::string& path) {
  if (path.size() <= 80) return path;
  return path.substr(0, 40) + "..." + path.substr(path.size() - 30) + " (" +
         std::to_string(path.size()) + " bytes)";
}

}  // namespace kinviz
