#pragma once
// Golden-image tolerances shared by the golden test and the tests that prove the comparison is
// useful (docs/testing.md explains the numbers): an image matches its golden image when the
// sizes agree, at most kMaxDifferentPixels pixels differ visibly (pixelmatch, threshold 0.1,
// anti-aliasing ignored) and the RMS channel difference stays under kMaxRms.

#include <cstdint>
#include <string>

#include "app/io/image_compare.hpp"

namespace kinviz::golden {

/// Perceptual metric: most visibly different, non-anti-aliased pixels accepted.
inline constexpr std::int64_t kMaxDifferentPixels = 24;
/// Guard on the RMS channel difference (0..255 units), catching faint widespread changes.
inline constexpr double kMaxRms = 2.0;

/// Returns true when `result` is within the golden tolerances.
inline bool matches(const CompareResult& result) {
  return !result.sizeMismatch && result.differentPixels <= kMaxDifferentPixels &&
         result.rms <= kMaxRms;
}

/// Returns the comparison figures and the tolerances, for failure messages.
inline std::string describe(const CompareResult& result) {
  return formatCompareResult(result, CompareMetric::Perceptual, double(kMaxDifferentPixels)) +
         "golden tolerances: perceptual <= " + std::to_string(kMaxDifferentPixels) +
         " pixels and rms <= " + std::to_string(kMaxRms) + "\n";
}

}  // namespace kinviz::golden
