#include "app/io/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace kinviz {

namespace {

// ---------------------------------------------------------------------------------------------
// Perceptual metric: a re-implementation of pixelmatch (Mapbox, ISC licence,
// https://github.com/mapbox/pixelmatch, v5): YIQ colour distance after Kotsarenko & Ramos,
// "Measuring perceived color difference using YIQ NTSC transmission color space in mobile
// applications", and anti-aliased pixel detection after Vysniauskas, "Anti-aliased Pixel and
// Intensity Slope Detector" (2009). Semi-transparent colours are blended over white.

// The largest possible YIQ distance (black against white), which scales the threshold.
constexpr double kMaxYiqDelta = 35215.0;

inline double rgb2y(double r, double g, double b) {
  return r * 0.29889531 + g * 0.58662247 + b * 0.11448223;
}
inline double rgb2i(double r, double g, double b) {
  return r * 0.59597799 - g * 0.27417610 - b * 0.32180189;
}
inline double rgb2q(double r, double g, double b) {
  return r * 0.21147017 - g * 0.52261711 + b * 0.31114694;
}
// Blends colour channel c with opacity a (0..1) over white.
inline double blendWhite(double c, double a) {
  return 255.0 + (c - 255.0) * a;
}

struct View {
  const std::uint8_t* p;
  int w, h;
  const std::uint8_t* at(int x, int y) const {
    return p + (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x) * 4;
  }
};

inline bool samePixel(const std::uint8_t* a, const std::uint8_t* b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3];
}

// Squared YIQ distance between two pixels, signed: negative when the first is brighter. With
// yOnly, the brightness difference y1 - y2 instead.
double colorDelta(const std::uint8_t* c1, const std::uint8_t* c2, bool yOnly) {
  if (samePixel(c1, c2)) return 0.0;
  double r1 = c1[0], g1 = c1[1], b1 = c1[2];
  double r2 = c2[0], g2 = c2[1], b2 = c2[2];
  if (c1[3] < 255) {
    const double a = c1[3] / 255.0;
    r1 = blendWhite(r1, a);
    g1 = blendWhite(g1, a);
    b1 = blendWhite(b1, a);
  }
  if (c2[3] < 255) {
    const double a = c2[3] / 255.0;
    r2 = blendWhite(r2, a);
    g2 = blendWhite(g2, a);
    b2 = blendWhite(b2, a);
  }
  const double y1 = rgb2y(r1, g1, b1);
  const double y2 = rgb2y(r2, g2, b2);
  const double y = y1 - y2;
  if (yOnly) return y;
  const double i = rgb2i(r1, g1, b1) - rgb2i(r2, g2, b2);
  const double q = rgb2q(r1, g1, b1) - rgb2q(r2, g2, b2);
  const double delta = 0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q;
  return y1 > y2 ? -delta : delta;
}

// True if pixel (x1, y1) has 3 or more neighbours of exactly its colour (image border counts
// as one).
bool hasManySiblings(const View& img, int x1, int y1) {
  const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, img.w - 1), y2 = std::min(y1 + 1, img.h - 1);
  const std::uint8_t* c = img.at(x1, y1);
  int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  for (int x = x0; x <= x2; ++x) {
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) continue;
      if (samePixel(c, img.at(x, y))) ++zeroes;
      if (zeroes > 2) return true;
    }
  }
  return false;
}

// True if pixel (x1, y1) of `img` is likely anti-aliasing: its neighbours include both a darker
// and a brighter pixel, at most two equal ones, and the darkest or brightest neighbour is part
// of a flat region (many siblings) in both `img` and `other`.
bool isAntialiased(const View& img, int x1, int y1, const View& other) {
  const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, img.w - 1), y2 = std::min(y1 + 1, img.h - 1);
  const std::uint8_t* c = img.at(x1, y1);
  int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  double minDelta = 0.0, maxDelta = 0.0;
  int minX = 0, minY = 0, maxX = 0, maxY = 0;
  for (int x = x0; x <= x2; ++x) {
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) continue;
      const double delta = colorDelta(c, img.at(x, y), true);
      if (delta == 0.0) {
        ++zeroes;
        if (zeroes > 2) return false;
      } else if (delta < minDelta) {
        minDelta = delta;
        minX = x;
        minY = y;
      } else if (delta > maxDelta) {
        maxDelta = delta;
        maxX = x;
        maxY = y;
      }
    }
  }
  if (minDelta == 0.0 || maxDelta == 0.0) return false;
  return (hasManySiblings(img, minX, minY) && hasManySiblings(other, minX, minY)) ||
         (hasManySiblings(img, maxX, maxY) && hasManySiblings(other, maxX, maxY));
}

void drawPixel(std::uint8_t* out, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  out[0] = r;
  out[1] = g;
  out[2] = b;
  out[3] = 255;
}

// pixelmatch's background: the brightness of `c`, faded towards white (alpha 0.1).
void drawFadedPixel(const std::uint8_t* c, std::uint8_t* out) {
  constexpr double kFade = 0.1;
  const double y = rgb2y(c[0], c[1], c[2]);
  const double v = blendWhite(y, kFade * c[3] / 255.0);
  const auto g = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0l, 255l));
  drawPixel(out, g, g, g);
}

void checkImage(const render::Image& img, const char* which) {
  if (img.width < 0 || img.height < 0 ||
      img.rgba.size() != static_cast<std::size_t>(img.width) * img.height * 4) {
    throw std::invalid_argument(std::string("compareImages: ") + which +
                                " image buffer does not match its size " +
                                std::to_string(img.width) + "x" + std::to_string(img.height));
  }
}

}  // namespace

CompareMetric parseCompareMetric(std::string_view name) {
  if (name == "rms") return CompareMetric::Rms;
  if (name == "max") return CompareMetric::Max;
  if (name == "perceptual") return CompareMetric::Perceptual;
  throw std::invalid_argument("unknown metric '" + std::string(name) +
                              "' (expected rms, max or perceptual)");
}

const char* compareMetricName(CompareMetric metric) {
  switch (metric) {
    case CompareMetric::Rms:
      return "rms";
    case CompareMetric::Max:
      return "max";
    case CompareMetric::Perceptual:
      return "perceptual";
  }
  return "?";
}

double CompareResult::value(CompareMetric metric) const {
  if (sizeMismatch) return std::numeric_limits<double>::infinity();
  switch (metric) {
    case CompareMetric::Rms:
      return rms;
    case CompareMetric::Max:
      return maxDifference;
    case CompareMetric::Perceptual:
      return static_cast<double>(differentPixels);
  }
  return std::numeric_limits<double>::infinity();
}

bool CompareResult::within(CompareMetric metric, double tolerance) const {
  return !sizeMismatch && value(metric) <= tolerance;
}

CompareResult compareImages(const render::Image& expected, const render::Image& actual,
                            const CompareOptions& options, render::Image* diff) {
  checkImage(expected, "expected");
  checkImage(actual, "actual");
  CompareResult r;
  r.expectedWidth = expected.width;
  r.expectedHeight = expected.height;
  r.actualWidth = actual.width;
  r.actualHeight = actual.height;
  if (expected.width != actual.width || expected.height != actual.height) {
    r.sizeMismatch = true;
    if (diff != nullptr) *diff = render::Image();
    return r;
  }
  const int w = expected.width, h = expected.height;
  r.pixelCount = static_cast<std::int64_t>(w) * h;
  if (diff != nullptr) *diff = render::Image(w, h);

  // RMS and max over every channel value.
  const std::size_t n = expected.rgba.size();
  std::uint64_t sumSq = 0;
  int maxDiff = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int d = std::abs(static_cast<int>(expected.rgba[i]) - static_cast<int>(actual.rgba[i]));
    sumSq += static_cast<std::uint64_t>(d * d);
    maxDiff = std::max(maxDiff, d);
  }
  r.rms = n == 0 ? 0.0 : std::sqrt(static_cast<double>(sumSq) / static_cast<double>(n));
  r.maxDifference = maxDiff;

  // Perceptual (pixelmatch).
  const View a{expected.rgba.data(), w, h};
  const View b{actual.rgba.data(), w, h};
  const double maxDelta = kMaxYiqDelta * options.threshold * options.threshold;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* pa = a.at(x, y);
      const std::uint8_t* pb = b.at(x, y);
      std::uint8_t* out = diff != nullptr ? diff->pixel(x, y) : nullptr;
      const double delta = colorDelta(pa, pb, false);
      if (std::abs(delta) > maxDelta) {
        if (!options.includeAntialiased &&
            (isAntialiased(a, x, y, b) || isAntialiased(b, x, y, a))) {
          ++r.antialiasedPixels;
          if (out != nullptr) drawPixel(out, 255, 255, 0);
        } else {
          ++r.differentPixels;
          if (out != nullptr) drawPixel(out, 255, 0, 0);
        }
      } else if (out != nullptr) {
        drawFadedPixel(pa, out);
      }
    }
  }
  return r;
}

std::string formatCompareResult(const CompareResult& result, CompareMetric metric,
                                double tolerance) {
  char line[256];
  std::string s;
  if (result.sizeMismatch) {
    std::snprintf(line, sizeof(line), "size mismatch: expected %dx%d, actual %dx%d\n",
                  result.expectedWidth, result.expectedHeight, result.actualWidth,
                  result.actualHeight);
    return line;
  }
  auto mark = [&](CompareMetric m) { return m == metric ? '*' : ' '; };
  std::snprintf(line, sizeof(line), "%c rms        %.4f\n", mark(CompareMetric::Rms), result.rms);
  s += line;
  std::snprintf(line, sizeof(line), "%c max        %d\n", mark(CompareMetric::Max),
                result.maxDifference);
  s += line;
  std::snprintf(
      line, sizeof(line), "%c perceptual %lld of %lld pixels (%lld anti-aliased ignored)\n",
      mark(CompareMetric::Perceptual), static_cast<long long>(result.differentPixels),
      static_cast<long long>(result.pixelCount), static_cast<long long>(result.antialiasedPixels));
  s += line;
  std::snprintf(line, sizeof(line), "%s %s (tolerance %g)\n",
                result.within(metric, tolerance) ? "within" : "outside", compareMetricName(metric),
                tolerance);
  s += line;
  return s;
}

}  // namespace kinviz
