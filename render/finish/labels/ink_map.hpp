#pragma once
// The ink of a picture as a map of pixels, for label placement to ask quickly how much ink a box
// covers. Each ink piece (label_ink.hpp) marks every cell it touches (conservative: a box whose
// cells hold no mark meets no piece), hard pieces on a layer of 1 px cells, soft ones (solids'
// faces, a cost by area only) on a layer of 2 px cells; a summed-area table of each (its rows
// counted as far down as boxes have asked) gives a box's count in four look-ups. The map covers
// a window of the picture (where labels may go); outside it nothing is marked. A map can be reset
// for another picture, keeping its memory. No GL.

#include <cstdint>
#include <vector>

#include "render/finish/labels/label_ink.hpp"

namespace kinviz::render {

class InkMap {
 public:
  InkMap() = default;
  /// An empty map of the pixels of columns x0 .. x1 - 1 and rows y0 .. y1 - 1.
  InkMap(int x0, int y0, int x1, int y1) { reset(x0, y0, x1, y1); }
  /// Empties the map and makes it cover columns x0 .. x1 - 1 and rows y0 .. y1 - 1.
  void reset(int x0, int y0, int x1, int y1);
  /// Marks the cells `piece` touches on its layer.
  void add(const InkPiece& piece);
  /// Marks the cells the closed box touches on the hard layer.
  void addBox(const Box2& box);
  /// The area (px^2) of the cells the closed box touches that hard ink marks, or soft ink. Ask
  /// only after the last add.
  float hard(const Box2& box) { return count(hard_, box); }
  float soft(const Box2& box) { return count(soft_, box); }

 private:
  struct Layer {
    int cell = 1;                               ///< pixels per cell, each way
    int x0 = 0, y0 = 0, width = 0, height = 0;  ///< the window's corner (px) and size (cells)
    /// Per row (width + 1 entries): +1 where a run of a piece starts and -1 after it ends (mod
    /// 2^16).
    std::vector<std::uint16_t> cells;
    /// (width + 1) x (height + 1): at (x, y) the marked cells of columns < x and rows < y,
    /// filled for y up to `counted`.
    std::vector<std::uint32_t> sums;
    int counted = 0;
    bool used = false;
  };
  void mark(Layer& layer, const std::vector<Eigen::Vector2f>& polygon, const Box2& bounds);
  float count(Layer& layer, const Box2& box);
  void use(Layer& layer);
  int x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0;
  Layer hard_, soft_;
};

}  // namespace kinviz::render
