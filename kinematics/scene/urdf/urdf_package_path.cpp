#include "kinematics/scene/urdf/urdf_package_path.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace kinviz {

namespace fs = std::filesystem;

namespace {

// How deep below a search path a package is looked for (ROS's own crawl has no bound; kinviz
// keeps every load within about a second, docs/limits.md).
constexpr int kMaxPackageDepth = 4;

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

bool isFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// The <name> of a package.xml, or "".
std::string packageXmlName(const fs::path& xml) {
  std::ifstream in(xml);
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto open = text.find("<name>");
  if (open == std::string::npos) return "";
  const auto close = text.find("</name>", open);
  if (close == std::string::npos) return "";
  std::string name = text.substr(open + 6, close - open - 6);
  const auto first = name.find_first_not_of(" \t\r\n");
  const auto last = name.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? "" : name.substr(first, last - first + 1);
}

// The folder of package `name` at or below `dir`, depth-first to kMaxPackageDepth.
std::optional<fs::path> findPackage(const fs::path& dir, const std::string& name, int depth) {
  if (!isFolder(dir)) return std::nullopt;
  if (dir.filename() == name) return dir;
  if (isFile(dir / "package.xml")) {
    // A package does not hold other packages (ROS stops here too).
    if (packageXmlName(dir / "package.xml") == name) return dir;
    return std::nullopt;
  }
  if (isFolder(dir / name)) return dir / name;
  if (depth >= kMaxPackageDepth) return std::nullopt;
  std::error_code ec;
  std::vector<fs::path> subs;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec)) subs.push_back(it->path());
  std::sort(subs.begin(), subs.end());
  for (const fs::path& s : subs)
    if (auto found = findPackage(s, name, depth + 1)) return found;
  return std::nullopt;
}

}  // namespace

std::vector<std::string> packageSearchPaths(const std::vector<std::string>& package_paths) {
  std::vector<std::string> out = package_paths;
  if (const char* ros = std::getenv("ROS_PACKAGE_PATH")) {
    std::string list = ros;
    std::size_t from = 0;
    while (from <= list.size()) {
      const auto colon = list.find(':', from);
      const std::string entry =
          list.substr(from, colon == std::string::npos ? colon : colon - from);
      if (!entry.empty()) out.push_back(entry);
      if (colon == std::string::npos) break;
      from = colon + 1;
    }
  }
  return out;
}

ResolvedMeshPath resolveMeshPath(const std::string& uri, const std::string& urdf_path,
                                 const std::vector<std::string>& search_paths) {
  ResolvedMeshPath r;
  const std::string package = "package://", file = "file://";
  if (uri.rfind(package, 0) == 0) {
    const std::string rest = uri.substr(package.size());
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (const std::string& dir : search_paths) {
      const auto found = findPackage(fs::path(dir), name, 0);
      if (!found) {
        r.tried.push_back(dir + " (no package '" + name + "')");
        continue;
      }
      const fs::path candidate = *found / inside;
      if (isFile(candidate)) {
        r.path = candidate.string();
        return r;
      }
      r.tried.push_back(candidate.string());
    }
    if (search_paths.empty())
      r.tried.push_back("no search paths (give --package-path DIR or set ROS_PACKAGE_PATH)");
    return r;
  }
  std::string path = uri.rfind(file, 0) == 0 ? uri.substr(file.size()) : uri;
  fs::path p(path);
  if (p.is_relative()) p = fs::path(urdf_path).parent_path() / p;
  if (isFile(p)) {
    r.path = p.string();
  } else {
    r.tried.push_back(p.string());
  }
  return r;
}

}  // namespace kinviz
