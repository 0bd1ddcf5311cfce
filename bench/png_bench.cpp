// PNG encoding of a representative 1920x1080 frame: the libdeflate encoder at several levels and
// filters, against stb_image_write. Reports ms per frame (Google Benchmark time), MB/s of raw
// RGBA input, and the output size in bytes (counter "bytes").

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "app/io/png.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

namespace {

using kinviz::render::Image;

void blend(Image& img, int x, int y, const std::uint8_t rgb[3], double a) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height || a <= 0) return;
  std::uint8_t* p = img.pixel(x, y);
  for (int c = 0; c < 3; ++c) {
    p[c] = static_cast<std::uint8_t>(std::lround(p[c] * (1 - a) + rgb[c] * a));
  }
}

// White background, shaded discs with anti-aliased edges, anti-aliased lines, and text-like
// clusters of small dark strokes: what a kinviz figure looks like.
Image representativeFrame(bool transparentBackground) {
  const int w = 1920, h = 1080;
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = p[1] = p[2] = 255;
      p[3] = transparentBackground ? 0 : 255;
    }
  }
  struct Disc {
    double cx, cy, r;
    std::uint8_t rgb[3];
  };
  const Disc discs[] = {{500, 500, 220, {70, 110, 200}},
                        {1200, 420, 160, {210, 90, 60}},
                        {1500, 760, 120, {80, 170, 90}}};
  for (const Disc& d : discs) {
    for (int y = static_cast<int>(d.cy - d.r - 2); y <= d.cy + d.r + 2; ++y) {
      for (int x = static_cast<int>(d.cx - d.r - 2); x <= d.cx + d.r + 2; ++x) {
        const double dist = std::hypot(x + 0.5 - d.cx, y + 0.5 - d.cy);
        const double coverage = std::clamp(d.r - dist + 0.5, 0.0, 1.0);
        // Lambert-like shading from the upper left.
        const double shade = 0.6 + 0.4 * std::clamp((d.cx - x + d.cy - y) / (2 * d.r), -1.0, 1.0);
        const std::uint8_t c[3] = {static_cast<std::uint8_t>(d.rgb[0] * shade),
                                   static_cast<std::uint8_t>(d.rgb[1] * shade),
                                   static_cast<std::uint8_t>(d.rgb[2] * shade)};
        blend(img, x, y, c, coverage);
        if (transparentBackground && coverage > 0) {
          std::uint8_t* p = img.pixel(x, y);
          p[3] = std::max<std::uint8_t>(p[3], static_cast<std::uint8_t>(255 * coverage));
        }
      }
    }
  }
  // Anti-aliased lines (arrows, frames, trajectories).
  const std::uint8_t black[3] = {20, 20, 20};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(0, w), uy(0, h);
  for (int k = 0; k < 40; ++k) {
    const double x0 = ux(rng), y0 = uy(rng), x1 = ux(rng), y1 = uy(rng);
    const int steps = static_cast<int>(std::hypot(x1 - x0, y1 - y0)) + 1;
    for (int s = 0; s <= steps; ++s) {
      const double x = x0 + (x1 - x0) * s / steps, y = y0 + (y1 - y0) * s / steps;
      const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
      const double fy = y - iy;
      blend(img, ix, iy, black, 1 - fy);
      blend(img, ix, iy + 1, black, fy);
    }
  }
  // Text-like noise: rows of 8x12 "glyphs" of random strokes.
  std::uniform_int_distribution<int> bit(0, 3);
  for (int line = 0; line < 12; ++line) {
    const int y0 = 40 + line * 20;
    for (int g = 0; g < 60; ++g) {
      const int x0 = 1300 + g * 9;
      for (int y = 0; y < 12; ++y) {
        for (int x = 0; x < 8; ++x) {
          if (bit(rng) == 0) blend(img, x0 + x, y0 + y, black, 0.3 + 0.7 * (bit(rng) / 3.0));
        }
      }
    }
  }
  return img;
}

void reportRate(benchmark::State& state, std::size_t outBytes) {
  const double raw = 1920.0 * 1080.0 * 4.0;
  state.SetBytesProcessed(static_cast<std::int64_t>(raw) * state.iterations());
  state.counters["bytes"] = static_cast<double>(outBytes);
}

void BM_EncodePng(benchmark::State& state) {
  const bool transparent = state.range(2) != 0;
  const Image img = representativeFrame(transparent);
  kinviz::PngOptions opt;
  opt.level = static_cast<int>(state.range(0));
  opt.filter = static_cast<kinviz::PngFilter>(state.range(1));
  std::size_t size = 0;
  for (auto _ : state) {
    std::vector<std::uint8_t> png = kinviz::encodePng(img, opt);
    size = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  reportRate(state, size);
}

// A real kinviz picture, decoded once: the PNG named by $KINVIZ_PNG_BENCH_IMAGE (a frame of
// `kinviz render two_link --size 1920x1080 --samples 4`, say), else the golden two-link figure
// (1600x1000).
const Image& kinvizFigure() {
  static const Image img = [] {
    const char* path = std::getenv("KINVIZ_PNG_BENCH_IMAGE");
    return kinviz::readPng(path ? std::string(path)
                                : std::string(KINVIZ_SOURCE_DIR) +
                                      "/tests/golden/two_link_figure.png");
  }();
  return img;
}

// The deflaters side by side (filter Sub): libdeflate (0) or zlib (1) at a level, zlib's stream
// in `pieces` pieces deflated on as many threads (CPU time then counts only this thread's; the
// wall time is the real time column). Frame: 0 the representative frame, 1 kinviz's figure.
void BM_EncodePngDeflater(benchmark::State& state) {
  const Image img = state.range(3) == 0 ? representativeFrame(false) : kinvizFigure();
  kinviz::PngOptions opt;
  opt.deflater = state.range(0) == 0 ? kinviz::PngDeflater::Libdeflate : kinviz::PngDeflater::Zlib;
  opt.level = static_cast<int>(state.range(1));
  opt.pieces = static_cast<int>(state.range(2));
  kinviz::PngEncoder encoder;
  std::size_t size = 0;
  for (auto _ : state) {
    const auto png = encoder.encode(img, opt);
    size = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  reportRate(state, size);
}

void BM_EncodePngRgbaOnly(benchmark::State& state) {
  const Image img = representativeFrame(false);
  kinviz::PngOptions opt;
  opt.level = static_cast<int>(state.range(0));
  opt.dropOpaqueAlpha = false;
  std::size_t size = 0;
  for (auto _ : state) {
    std::vector<std::uint8_t> png = kinviz::encodePng(img, opt);
    size = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  reportRate(state, size);
}

void BM_StbWritePng(benchmark::State& state) {
  const Image img = representativeFrame(false);
  std::size_t size = 0;
  for (auto _ : state) {
    int len = 0;
    unsigned char* png =
        stbi_write_png_to_mem(img.rgba.data(), img.width * 4, img.width, img.height, 4, &len);
    size = static_cast<std::size_t>(len);
    benchmark::DoNotOptimize(png);
    std::free(png);
  }
  reportRate(state, size);
}

void BM_DecodePng(benchmark::State& state) {
  const std::vector<std::uint8_t> png = kinviz::encodePng(representativeFrame(false));
  for (auto _ : state) {
    Image img = kinviz::decodePng(png);
    benchmark::DoNotOptimize(img.rgba.data());
  }
  reportRate(state, png.size());
}

// Filter enum order: None=0, Sub=1, Up=2, Paeth=3, Adaptive=4.
BENCHMARK(BM_EncodePng)
    ->ArgNames({"level", "filter", "transparent"})
    ->Args({1, 4, 0})
    ->Args({2, 4, 0})
    ->Args({3, 4, 0})
    ->Args({6, 4, 0})
    ->Args({1, 0, 0})
    ->Args({1, 1, 0})
    ->Args({1, 2, 0})
    ->Args({1, 3, 0})
    ->Args({2, 1, 0})
    ->Args({2, 2, 0})
    ->Args({1, 4, 1})
    ->Args({2, 4, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodePngDeflater)
    ->ArgNames({"zlib", "level", "pieces", "figure"})
    ->ArgsProduct({{0}, {1, 2}, {1}, {0, 1}})
    ->ArgsProduct({{1}, {1, 2, 6}, {1, 2}, {0, 1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodePngRgbaOnly)->ArgNames({"level"})->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StbWritePng)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodePng)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
