#include "app/io/scene_source.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>

#include "app/cli/args.hpp"
#include "app/cli/short_path.hpp"
#include "app/io/embedded_scenes.hpp"
#include "app/io/input_files.hpp"
#include "kinematics/motion/did_you_mean.hpp"

namespace kinviz {

namespace {

const char* fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// The --package-path folders of this run.
std::vector<std::string>& packagePaths() {
  static std::vector<std::string> paths;
  return paths;
}

// Each note once per run, however often the scene is loaded.
void printNotes(const Scene& scene) {
  static std::mutex mutex;
  static std::set<std::string> printed;
  const std::lock_guard<std::mutex> lock(mutex);
  for (const std::string& note : scene.notes)
    if (printed.insert(note).second) std::cerr << note << "\n";
}

}  // namespace

Args& addPackagePathOption(Args& args) {
  return args.option("package-path",
                     "a folder holding the packages of a URDF's package:// meshes (repeatable; "
                     "then ROS_PACKAGE_PATH)",
                     true);
}

void usePackagePaths(const Args& args) {
  packagePaths() = args.all("package-path");
}

std::string shortName(const std::string& path) {
  return shortPath(path);
}

Scene loadScene(const std::string& name_or_path, const std::vector<Override>& overrides) {
  for (const EmbeddedScene& s : embeddedScenes()) {
    if (s.name == name_or_path) {
      // A built-in scene's robot is in the assets/robots folder of the source tree.
      SceneFiles files{std::string(KINVIZ_ASSETS_DIR) + "/scenes", packagePaths()};
      Scene scene =
          parseScene(std::string(s.yaml), std::string(s.name) + ".yaml", overrides, files);
      if (scene.name.empty()) scene.name = std::string(s.name);
      printNotes(scene);
      return scene;
    }
  }
  struct stat st {};
  if (::stat(name_or_path.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ENAMETOOLONG)
      throw SceneError(shortName(name_or_path), 1, 1,
                       "the path is " + std::to_string(name_or_path.size()) +
                           " bytes long, longer than the system allows (" + std::strerror(err) +
                           ")");
    if (err != ENOENT && err != ENOTDIR)
      throw SceneError(name_or_path, 1, 1,
                       std::string("cannot read the scene file: ") + std::strerror(err));
    std::vector<std::string> names;
    for (const EmbeddedScene& s : embeddedScenes()) names.emplace_back(s.name);
    throw SceneError(name_or_path, 1, 1,
                     "no such scene file, and not a built-in example" +
                         didYouMean(name_or_path, names) + " (see 'kinviz examples')");
  }
  // A FIFO or device would be read until it ends, which may be never.
  if (!S_ISREG(st.st_mode))
    throw SceneError(name_or_path, 1, 1,
                     std::string("the scene is ") + fileKind(st.st_mode) +
                         ", not a regular file, expected a YAML scene file");
  if (std::uint64_t(st.st_size) > kMaxSceneFileBytes)
    throw SceneError(name_or_path, 1, 1,
                     "the scene file has " + std::to_string(st.st_size) +
                         " bytes, more than the limit of " + std::to_string(kMaxSceneFileBytes) +
                         " (see docs/limits.md)");
  noteInputFile(name_or_path);
  Scene scene = loadSceneFile(name_or_path, overrides, SceneFiles{std::nullopt, packagePaths()});
  if (scene.name.empty()) scene.name = std::filesystem::path(name_or_path).stem().string();
  printNotes(scene);
  return scene;
}

std::vector<Override> parseOverrides(const std::vector<std::string>& sets) {
  std::vector<Override> out;
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw UsageError("--set needs NAME=VALUE (e.g. --set a1=1.2 or --set theta2=0.3*t), got '" +
                       s + "'");
    out.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  return out;
}

}  // namespace kinviz
