#pragma once
// Where a frame needs its multisampled pass. Lines, arrows, markers and text are anti-aliased in
// their shaders; only the solids' edges need MSAA. llvmpipe's multisampled clear, draw and
// resolve cost time in proportion to the pixels they cover, so the renderer multisamples only
// the pixels the solids can reach: a few rectangles that follow each solid's projected bounding
// box band by band (a diagonal link bar gets a staircase, not its whole bounding square).
// No GL here, so tests can check the regions directly.

#include <utility>
#include <vector>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// A rectangle of pixels; x, y are its first column and row (rows top-down, as in the image).
struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;
  long area() const { return long(w) * long(h); }
};

/// True when the renderer draws `mesh`: finite positive size, finite pose, alpha > 0.
bool isDrawable(const Mesh& mesh);

/// The bounding box of the mesh's shape in its own coordinates (before its pose): the lower and
/// the upper corner (see draw_list.hpp for the unit shapes).
std::pair<Eigen::Vector3f, Eigen::Vector3f> localBounds(const Mesh& mesh);

/// The rectangles of a width x height frame that hold every drawable solid of `list` with
/// `margin_px` pixels around its projected bounding box (outlines and edge anti-aliasing fit in
/// the margin). The frame is cut into bands of `band_px` rows; in each band every solid covers
/// the columns its bounding box reaches there. Rectangles do not overlap; bands with the same
/// columns are merged. Empty without solids; the whole frame when a solid reaches behind a
/// perspective camera's eye.
std::vector<PixelRect> solidRegions(const DrawList& list, int width, int height, float margin_px,
                                    int band_px = 32);

}  // namespace kinviz::render
