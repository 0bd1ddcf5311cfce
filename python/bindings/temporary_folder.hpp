#pragma once
// A private folder for one call's output files: the module runs a command with its output there,
// reads the file back as bytes and removes the folder, whatever happens.

#include <cstdint>
#include <filesystem>
#include <string>

namespace kinviz::python {

/// A fresh folder under the system's temporary folder, removed with everything in it on
/// destruction. Throws IoError when it cannot be made.
class TemporaryFolder {
 public:
  TemporaryFolder();
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The whole content of a file. Throws IoError naming it when it cannot be read.
std::string readBytes(const std::filesystem::path& path);

}  // namespace kinviz::python
