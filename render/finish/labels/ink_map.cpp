#include "render/finish/labels/ink_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinviz::render {

namespace {

// The soft layer's cells (pixels each way).
constexpr int kSoftCell = 2;

int floorDiv(float v, int cell) {
  return int(std::floor(v / float(cell)));
}

}  // namespace

void InkMap::reset(int x0, int y0, int x1, int y1) {
  x0_ = x0, y0_ = y0, x1_ = std::max(x0, x1), y1_ = std::max(y0, y1);
  hard_.cell = 1;
  soft_.cell = kSoftCell;
  hard_.used = soft_.used = false;
  use(hard_);
}

void InkMap::use(Layer& layer) {
  if (layer.used) return;
  layer.used = true;
  layer.x0 = x0_, layer.y0 = y0_;
  layer.width = (x1_ - x0_ + layer.cell - 1) / layer.cell;
  layer.height = (y1_ - y0_ + layer.cell - 1) / layer.cell;
  const std::size_t w = std::size_t(layer.width + 1);
  layer.cells.assign(w * std::size_t(layer.height), 0);
  layer.sums.resize(w * std::size_t(layer.height + 1));
  std::fill_n(layer.sums.begin(), w, 0u);  // row 0
  layer.counted = 0;
}

void InkMap::add(const InkPiece& piece) {
  if (piece.soft) use(soft_);
  mark(piece.soft ? soft_ : hard_, piece.polygon, piece.bounds);
}

void InkMap::addBox(const Box2& b) {
  mark(hard_, {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}}, b);
}

void InkMap::mark(Layer& layer, const std::vector<Eigen::Vector2f>& polygon, const Box2& bounds) {
  if (polygon.empty() || layer.width == 0) return;
  const int cell = layer.cell;
  const int row0 = std::max(0, floorDiv(bounds.y0 - float(layer.y0), cell));
  const int row1 = std::min(layer.height - 1, floorDiv(bounds.y1 - float(layer.y0), cell));
  if (row0 > row1 || bounds.x1 < float(layer.x0) ||
      bounds.x0 >= float(layer.x0 + cell * layer.width))
    return;
  const std::size_t n = polygon.size();
  for (int r = row0; r <= row1; ++r) {
    // The x extent of the convex polygon within the row's band [lo, hi]: its vertices in the
    // band and its edges' crossings of the band's two lines.
    const float lo = float(layer.y0 + r * cell), hi = lo + float(cell);
    float xa = std::numeric_limits<float>::infinity(), xb = -xa;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2f& a = polygon[i];
      const Eigen::Vector2f& b = polygon[(i + 1) % n];
      if (a.y() >= lo && a.y() <= hi) xa = std::min(xa, a.x()), xb = std::max(xb, a.x());
      for (const float line : {lo, hi}) {
        if ((a.y() - line) * (b.y() - line) < 0.0f) {
          const float x = a.x() + (line - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
          xa = std::min(xa, x), xb = std::max(xb, x);
        }
      }
    }
    if (!(xa <= xb)) continue;
    const int c0 = std::max(0, floorDiv(xa - float(layer.x0), cell));
    const int c1 = std::min(layer.width - 1, floorDiv(xb - float(layer.x0), cell));
    if (c0 > c1) continue;
    std::uint16_t* row = layer.cells.data() + std::size_t(r) * std::size_t(layer.width + 1);
    row[c0] = std::uint16_t(row[c0] + 1u);
    row[c1 + 1] = std::uint16_t(row[c1 + 1] - 1u);
  }
}

float InkMap::count(Layer& layer, const Box2& box) {
  if (!layer.used || layer.width == 0) return 0.0f;
  // The cells the closed box touches, in the window.
  const int cell = layer.cell;
  const int c0 = std::max(0, floorDiv(box.x0 - float(layer.x0), cell));
  const int c1 = std::min(layer.width - 1, floorDiv(box.x1 - float(layer.x0), cell));
  const int r0 = std::max(0, floorDiv(box.y0 - float(layer.y0), cell));
  const int r1 = std::min(layer.height - 1, floorDiv(box.y1 - float(layer.y0), cell));
  if (c0 > c1 || r0 > r1) return 0.0f;
  const std::size_t w = std::size_t(layer.width + 1);
  // The table down to row r1 + 1: each row's running count of its marked cells (from its
  // starts and ends of runs) added to the row above.
  for (; layer.counted <= r1; ++layer.counted) {
    const std::uint16_t* row = layer.cells.data() + std::size_t(layer.counted) * w;
    const std::uint32_t* above = layer.sums.data() + std::size_t(layer.counted) * w;
    std::uint32_t* out = layer.sums.data() + std::size_t(layer.counted + 1) * w;
    std::uint16_t runs = 0;
    std::uint32_t in_row = 0;
    out[0] = 0;
    for (std::size_t x = 0; x + 1 < w; ++x) {
      runs = std::uint16_t(runs + row[x]);
      in_row += runs != 0 ? 1u : 0u;
      out[x + 1] = above[x + 1] + in_row;
    }
  }
  const auto at = [&](int x, int y) { return layer.sums[std::size_t(y) * w + std::size_t(x)]; };
  const std::uint32_t cells = at(c1 + 1, r1 + 1) - at(c0, r1 + 1) - at(c1 + 1, r0) + at(c0, r0);
  return float(cells) * float(cell * cell);
}

}  // namespace kinviz::render
