#pragma once
// Image comparison shared by `kinviz compare` and the golden-image tests: RMS and maximum
// channel difference, and a perceptual count of differing pixels that ignores anti-aliasing.

#include <cstdint>
#include <string>
#include <string_view>

#include "render/draw_list/image.hpp"

namespace kinviz {

/// Which comparison figure a tolerance applies to.
enum class CompareMetric {
  Rms,        ///< sqrt(mean((a-b)^2)) over every channel value, 0..255 units
  Max,        ///< max |a-b| over every channel value, 0..255
  Perceptual  ///< number of pixels that differ visibly and are not anti-aliasing
};

/// Returns the metric named "rms", "max" or "perceptual"; throws std::invalid_argument otherwise.
CompareMetric parseCompareMetric(std::string_view name);
/// Returns "rms", "max" or "perceptual".
const char* compareMetricName(CompareMetric metric);

/// Settings of the perceptual metric (pixelmatch's defaults).
struct CompareOptions {
  double threshold = 0.1;           ///< YIQ colour distance threshold, 0..1
  bool includeAntialiased = false;  ///< count anti-aliased pixels as differences too
};

/// All figures of one comparison. With sizeMismatch set, only the sizes are meaningful.
struct CompareResult {
  bool sizeMismatch = false;
  int expectedWidth = 0, expectedHeight = 0;
  int actualWidth = 0, actualHeight = 0;
  double rms = 0.0;                    ///< RMS channel difference, 0..255
  int maxDifference = 0;               ///< largest channel difference, 0..255
  std::int64_t differentPixels = 0;    ///< perceptual: visible, non-anti-aliased differences
  std::int64_t antialiasedPixels = 0;  ///< pixels above threshold but classed as anti-aliasing
  std::int64_t pixelCount = 0;         ///< width * height

  /// Returns the figure of `metric` (infinity when the sizes differ).
  double value(CompareMetric metric) const;
  /// Returns true when sizes match and value(metric) <= tolerance.
  bool within(CompareMetric metric, double tolerance) const;
};

/// Compares `actual` against `expected`. If `diff` is given it receives (for equal sizes) an
/// image of the expected size: visible differences red, anti-aliasing differences yellow, over
/// a faded grey copy of `expected`. Throws std::invalid_argument on a malformed Image.
CompareResult compareImages(const render::Image& expected, const render::Image& actual,
                            const CompareOptions& options = {}, render::Image* diff = nullptr);

/// Returns a human-readable multi-line summary of all figures, marking `metric` with '*'.
std::string formatCompareResult(const CompareResult& result, CompareMetric metric,
                                double tolerance);

}  // namespace kinviz
