#include "app/cli/output_path.hpp"

#include <limits.h>
#include <sys/stat.h>

#include <cctype>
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
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".gif" || ext == ".mp4" || ext == ".webm")
    throw UsageError("option " + optionSpelling(option) + ": '" + shortName(path) +
                     "' names a video, but " + optionSpelling(option) +
                     " is the folder for the PNG frames; expected --video " + shortName(path) +
                     " for the video (and " + optionSpelling(option) + " FOLDER for the frames)");
  if (ext == ".png" || ext == ".svg" || ext == ".pdf")
    throw UsageError("option " + optionSpelling(option) + ": '" + shortName(path) +
                     "' names a picture, but " + optionSpelling(option) +
                     " is the folder for the PNG frames; expected a folder name (kinviz figure "
                     "-o " +
                     shortName(path) + " draws one picture)");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
    throw UsageError("option " + optionSpelling(option) + ": '" + shortName(path) +
                     "' exists and is not a folder, expected a folder for the frames");
}

}  // namespace kinviz

namespace kinviz {

void checkNotAnInput(const std::string& path, const std::vector<std::string>& inputs,
                     const std::string& option) {
  struct stat out {};
  if (::stat(path.c_str(), &out) != 0 || !S_ISREG(out.st_mode)) return;
  for (const std::string& input : inputs) {
    struct stat in {};
    if (::stat(input.c_str(), &in) != 0 || !S_ISREG(in.st_mode)) continue;
    if (in.st_dev == out.st_dev && in.st_ino == out.st_ino)
      throw UsageError("option " + optionSpelling(option) + ": '" + shortName(path) +
                       "' is also an input of the command" +
                       (path == input ? std::string() : " ('" + shortName(input) + "')") +
                       ", expected another file name (an input is never written over)");
  }
}

}  // namespace kinviz
