#pragma once
// An 8-bit RGBA image in memory, rows top-down. No GL.

#include <cstdint>
#include <vector>

namespace kinviz::render {

/// 8-bit RGBA pixels, row-major, first row at the top; size = width * height * 4.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  std::uint8_t* pixel(int x, int y) {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

}  // namespace kinviz::render
