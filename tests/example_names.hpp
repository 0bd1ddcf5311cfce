#pragma once
// The built-in examples (the YAML files of assets/scenes, by name, sorted) that a test going over
// every example checks. KINVIZ_EXAMPLES_EVERY=N in the environment keeps every Nth of them (the
// first, then each Nth after it) and two_link, whose scene other checks use: the sanitizer build
// sets it (tests/CMakeLists.txt), where the same drawing and evaluation code costs ten times as
// much; the Release build checks every example.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace kinviz::test_support {

/// Every Nth example is kept (KINVIZ_EXAMPLES_EVERY, 1 when unset).
inline std::size_t examplesEvery() {
  const char* every = std::getenv("KINVIZ_EXAMPLES_EVERY");
  return every != nullptr ? std::size_t(std::max(1L, std::strtol(every, nullptr, 10))) : 1u;
}

/// Whether exampleNames() is every example: figures over all of them (a share of frames with
/// leader lines, say) are only compared with their bounds then.
inline bool checksEveryExample() {
  return examplesEvery() == 1;
}

inline std::vector<std::string> exampleNames() {
  namespace fs = std::filesystem;
  std::vector<std::string> all;
  for (const auto& e : fs::directory_iterator(fs::path(KINVIZ_SOURCE_DIR) / "assets" / "scenes"))
    if (e.path().extension() == ".yaml") all.push_back(e.path().stem().string());
  std::sort(all.begin(), all.end());
  const std::size_t n = examplesEvery();
  std::vector<std::string> kept;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (i % n == 0 || all[i] == "two_link") kept.push_back(all[i]);
  return kept;
}

}  // namespace kinviz::test_support
