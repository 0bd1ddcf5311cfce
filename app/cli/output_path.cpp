#include "app/cli/output_path.hpp"

#include <limits.h>
#include <sys/stat.h>

#include <filesystem>

#include "app/cli/args.hpp"
#include "app/io/scene_source.hpp"

namespace kinviz {

namespace {

void checkLengths(const std::string& path, const std::string& option, const char* what) {
  if (path.empty())
    throw UsageError("option " + optionSpelling(option) + ": the " + what +
                     " name is empty, expected a path");
  if (path.size() >= PATH_MAX)
    throw UsageError("option " + optionSpelling(option) + ": '" + shortName(path) +
                     "' is longer than " + std::to_string(PATH_MAX - 1) +
                     " bytes, expected a shorter path (see docs/limits.md)");
  for (const auto& part : std::filesystem::path(path)) {
    if (part.native().size() > NAME_MAX)
      throw UsageError("option " + optionSpelling(option) + ": the name '" +
                       shortName(part.native()) + "' is longer than " + std::to_string(NAME_MAX) +
                       " bytes, expected at most " + std::to_string(NAME_MAX) +
                       " bytes per name (see docs/limits.md)");
  }
}

}  // namespace

void checkOutputFile(const std::string& path, const std::string& option) {
  checkLengths(path, option, "file");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // a new file
  const char* kind = S_ISDIR(st.st_mode)    ? "a folder"
                     : S_ISBLK(st.st_mode)  ? "a block device"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                                            : nullptr;
  if (kind != nullptr)
    throw UsageError("option " + optionSpelling(option) + ": '" + shortName(path) + "' is " + kind +
                     ", expected a file name");
}

void checkOutputFolder(const std::string& path, const std::string& option) {
  checkLengths(path, option, "folder");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
    throw UsageError("option " + optionSpelling(option) + ": '" + shortName(path) +
                     "' exists and is not a folder, expected a folder for the frames");
}

}  // namespace kinviz
