#include "app/io/image_compare.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace kinviz {
namespace {

render::Image filled(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                     std::uint8_t a = 255) {
  render::Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
      p[3] = a;
    }
  }
  return img;
}

void setPixel(render::Image& img, int x, int y, std::uint8_t v) {
  std::uint8_t* p = img.pixel(x, y);
  p[0] = p[1] = p[2] = v;
  p[3] = 255;
}

void fillRect(render::Image& img, int x0, int y0, int w, int h, std::uint8_t v) {
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = x0; x < x0 + w; ++x) setPixel(img, x, y, v);
  }
}

// A dark disc on white with anti-aliased edges: each pixel's grey level is the disc's coverage
// of that pixel, estimated with ss x ss samples.
render::Image disc(int size, double cx, double cy, double radius, int ss) {
  render::Image img = filled(size, size, 255, 255, 255);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      int inside = 0;
      for (int j = 0; j < ss; ++j) {
        for (int i = 0; i < ss; ++i) {
          const double px = x + (i + 0.5) / ss, py = y + (j + 0.5) / ss;
          if ((px - cx) * (px - cx) + (py - cy) * (py - cy) <= radius * radius) ++inside;
        }
      }
      const double coverage = static_cast<double>(inside) / (ss * ss);
      setPixel(img, x, y, static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - coverage))));
    }
  }
  return img;
}

// Draws a crude "label": a few glyph-like strokes starting at (x0, y0).
void drawLabel(render::Image& img, int x0, int y0) {
  fillRect(img, x0, y0, 1, 7, 0);          // |
  fillRect(img, x0 + 3, y0, 4, 1, 0);      // -
  fillRect(img, x0 + 3, y0 + 3, 3, 1, 0);  // -
  fillRect(img, x0 + 3, y0, 1, 7, 0);      // F
  fillRect(img, x0 + 9, y0 + 6, 5, 1, 0);  // L
  fillRect(img, x0 + 9, y0, 1, 7, 0);
}

TEST(ImageCompare, IdenticalImagesAreZeroOnEveryMetric) {
  render::Image a = disc(48, 24, 24, 12, 4);
  drawLabel(a, 3, 3);
  const CompareResult r = compareImages(a, a);
  EXPECT_FALSE(r.sizeMismatch);
  EXPECT_EQ(r.rms, 0.0);
  EXPECT_EQ(r.maxDifference, 0);
  EXPECT_EQ(r.differentPixels, 0);
  EXPECT_EQ(r.antialiasedPixels, 0);
  EXPECT_EQ(r.pixelCount, 48 * 48);
  for (CompareMetric m : {CompareMetric::Rms, CompareMetric::Max, CompareMetric::Perceptual}) {
    EXPECT_TRUE(r.within(m, 0.0));
  }
}

TEST(ImageCompare, MissingOnePixelLineFailsPerceptualAndMax) {
  render::Image expected = filled(64, 64, 255, 255, 255);
  fillRect(expected, 5, 30, 54, 1, 0);                                     // horizontal 1-px line
  for (int i = 0; i < 40; ++i) setPixel(expected, 10 + i, 4 + i / 2, 40);  // slanted 1-px line
  const render::Image actual = filled(64, 64, 255, 255, 255);
  const CompareResult r = compareImages(expected, actual);
  EXPECT_EQ(r.differentPixels, 54 + 40);
  EXPECT_EQ(r.maxDifference, 255);
  EXPECT_FALSE(r.within(CompareMetric::Perceptual, 0));
  EXPECT_FALSE(r.within(CompareMetric::Max, 0));
  // The other direction (a line that should not be there) fails as well.
  EXPECT_EQ(compareImages(actual, expected).differentPixels, 54 + 40);
}

TEST(ImageCompare, ShiftedBlockAndLabelFail) {
  render::Image expected = filled(64, 48, 255, 255, 255);
  fillRect(expected, 20, 20, 10, 10, 30);
  render::Image shifted = filled(64, 48, 255, 255, 255);
  fillRect(shifted, 23, 20, 10, 10, 30);
  const CompareResult block = compareImages(expected, shifted);
  EXPECT_EQ(block.differentPixels, 2 * 3 * 10);
  EXPECT_FALSE(block.within(CompareMetric::Perceptual, 0));

  render::Image labelA = filled(64, 48, 255, 255, 255);
  drawLabel(labelA, 10, 10);
  render::Image labelB = filled(64, 48, 255, 255, 255);
  drawLabel(labelB, 12, 10);
  const CompareResult label = compareImages(labelA, labelB);
  EXPECT_GT(label.differentPixels, 10);
  EXPECT_FALSE(label.within(CompareMetric::Perceptual, 0));
}

TEST(ImageCompare, AntiAliasingNoisePassesPerceptual) {
  // The same disc, rasterised with a different sampling grid and a slightly moved centre: only
  // edge coverage values differ.
  const render::Image a = disc(64, 32.0, 32.0, 18.0, 4);
  const render::Image b = disc(64, 32.15, 31.9, 18.0, 5);
  const CompareResult r = compareImages(a, b);
  EXPECT_GT(r.maxDifference, 20);     // the edges really differ ...
  EXPECT_GT(r.antialiasedPixels, 0);  // ... visibly, but as anti-aliasing
  EXPECT_EQ(r.differentPixels, 0);    // so the perceptual metric passes
  EXPECT_TRUE(r.within(CompareMetric::Perceptual, 0));
  EXPECT_FALSE(r.within(CompareMetric::Max, 0));
  // Counting anti-aliasing as difference turns them into failures.
  CompareOptions strict;
  strict.includeAntialiased = true;
  EXPECT_EQ(compareImages(a, b, strict).differentPixels, r.antialiasedPixels);
}

TEST(ImageCompare, RmsKnownValue) {
  // 2x1 pixels, 8 channel values; differences 30 (pixel 0 red) and 40 (pixel 1 green):
  // rms = sqrt((30^2 + 40^2) / 8) = sqrt(312.5).
  render::Image a = filled(2, 1, 0, 0, 0);
  render::Image b = a;
  b.pixel(0, 0)[0] = 30;
  b.pixel(1, 0)[1] = 40;
  const CompareResult r = compareImages(a, b);
  EXPECT_DOUBLE_EQ(r.rms, std::sqrt(312.5));
  EXPECT_EQ(r.maxDifference, 40);
  EXPECT_TRUE(r.within(CompareMetric::Rms, 17.68));
  EXPECT_FALSE(r.within(CompareMetric::Rms, 17.67));
  // A uniform offset of 10 on every channel, alpha included, gives rms 10 exactly.
  const CompareResult u =
      compareImages(filled(5, 3, 100, 100, 100, 100), filled(5, 3, 110, 110, 110, 110));
  EXPECT_DOUBLE_EQ(u.rms, 10.0);
  EXPECT_EQ(u.maxDifference, 10);
}

TEST(ImageCompare, SmallColourChangeBelowThresholdIsNotCounted) {
  // YIQ distance of a grey step of 10 is 0.5053 * 10^2 ~ 50.5 < 35215 * 0.01.
  const CompareResult r = compareImages(filled(8, 8, 120, 120, 120), filled(8, 8, 130, 130, 130));
  EXPECT_EQ(r.differentPixels, 0);
  EXPECT_EQ(r.maxDifference, 10);
  // Red against white is far above it.
  const CompareResult s = compareImages(filled(8, 8, 255, 255, 255), filled(8, 8, 255, 0, 0));
  EXPECT_EQ(s.differentPixels, 64);
}

TEST(ImageCompare, TransparentPixelsAreBlendedOverWhite) {
  // Fully transparent black looks like white: no perceptual difference, but max sees it.
  const CompareResult r = compareImages(filled(4, 4, 255, 255, 255), filled(4, 4, 0, 0, 0, 0));
  EXPECT_EQ(r.differentPixels, 0);
  EXPECT_EQ(r.maxDifference, 255);
}

TEST(ImageCompare, DiffImageColours) {
  render::Image expected = filled(32, 32, 255, 255, 255);
  fillRect(expected, 2, 2, 6, 6, 0);    // an unchanged black square
  fillRect(expected, 4, 20, 20, 1, 0);  // a line missing in actual
  render::Image actual = expected;
  fillRect(actual, 4, 20, 20, 1, 255);
  render::Image diff;
  const CompareResult r = compareImages(expected, actual, {}, &diff);
  ASSERT_EQ(diff.width, 32);
  ASSERT_EQ(diff.height, 32);
  EXPECT_EQ(r.differentPixels, 20);
  auto rgba = [&](int x, int y) {
    const std::uint8_t* p = diff.pixel(x, y);
    return std::vector<int>{p[0], p[1], p[2], p[3]};
  };
  EXPECT_EQ(rgba(10, 20), (std::vector<int>{255, 0, 0, 255}));      // difference: red
  EXPECT_EQ(rgba(30, 30), (std::vector<int>{255, 255, 255, 255}));  // white stays white
  EXPECT_EQ(rgba(4, 4), (std::vector<int>{230, 230, 230, 255}));    // black fades to light grey

  // Anti-aliasing differences are yellow.
  const render::Image a = disc(64, 32.0, 32.0, 18.0, 4);
  const render::Image b = disc(64, 32.15, 31.9, 18.0, 5);
  render::Image aaDiff;
  const CompareResult aa = compareImages(a, b, {}, &aaDiff);
  ASSERT_GT(aa.antialiasedPixels, 0);
  std::int64_t yellow = 0, red = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const std::uint8_t* p = aaDiff.pixel(x, y);
      if (p[0] == 255 && p[1] == 255 && p[2] == 0) ++yellow;
      if (p[0] == 255 && p[1] == 0 && p[2] == 0) ++red;
    }
  }
  EXPECT_EQ(yellow, aa.antialiasedPixels);
  EXPECT_EQ(red, 0);
}

TEST(ImageCompare, SizeMismatchIsAlwaysDifferent) {
  render::Image diff(3, 3);
  const CompareResult r = compareImages(filled(4, 4, 0, 0, 0), filled(4, 5, 0, 0, 0), {}, &diff);
  EXPECT_TRUE(r.sizeMismatch);
  EXPECT_EQ(r.actualHeight, 5);
  EXPECT_FALSE(r.within(CompareMetric::Rms, 1e9));
  EXPECT_FALSE(r.within(CompareMetric::Perceptual, 1e9));
  EXPECT_EQ(diff.width, 0);
  EXPECT_NE(formatCompareResult(r, CompareMetric::Rms, 0)
                .find("size mismatch: expected 4x4, "
                      "actual 4x5"),
            std::string::npos);
}

TEST(ImageCompare, MetricNames) {
  EXPECT_EQ(parseCompareMetric("rms"), CompareMetric::Rms);
  EXPECT_EQ(parseCompareMetric("max"), CompareMetric::Max);
  EXPECT_EQ(parseCompareMetric("perceptual"), CompareMetric::Perceptual);
  EXPECT_THROW(parseCompareMetric("mse"), std::invalid_argument);
  EXPECT_STREQ(compareMetricName(CompareMetric::Perceptual), "perceptual");
}

TEST(ImageCompare, MalformedImageThrows) {
  render::Image bad(2, 2);
  bad.rgba.resize(3);
  EXPECT_THROW(compareImages(bad, bad), std::invalid_argument);
}

}  // namespace
}  // namespace kinviz
