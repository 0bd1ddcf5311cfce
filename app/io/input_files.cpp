#include "app/io/input_files.hpp"

#include <sys/stat.h>

#include <mutex>
#include <set>
#include <utility>

namespace kinviz {

namespace {

using FileId = std::pair<dev_t, ino_t>;

std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}

std::set<FileId>& registry() {
  static std::set<FileId> files;
  return files;
}

}  // namespace

void noteInputFile(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;
  const std::lock_guard<std::mutex> lock(registryMutex());
  registry().insert({st.st_dev, st.st_ino});
}

bool isInputFile(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  const std::lock_guard<std::mutex> lock(registryMutex());
  return registry().count({st.st_dev, st.st_ino}) != 0;
}

void forgetInputFiles() {
  const std::lock_guard<std::mutex> lock(registryMutex());
  registry().clear();
}

}  // namespace kinviz
