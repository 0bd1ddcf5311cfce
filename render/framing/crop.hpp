#pragma once
// Cropping a finished picture to its content: the pixel box of everything it draws (the ink of
// every solid (its outline, framing_items.hpp), line, arrow, marker, leader line and label with
// its halo; the ground grid is a backdrop and does not count), grown by a margin, as whole pixels.
// The backends draw that rectangle of the picture (VectorOptions::crop, renderRaster) and a GL
// image is cut to it (cropImage); what lies outside the original image is background. No GL.

#include <optional>

#include "render/draw_list/draw_list.hpp"
#include "render/draw_list/image.hpp"

namespace kinviz::render {

/// A rectangle of whole pixels of a picture (x right, y down); it may reach beyond the image.
struct CropRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool operator==(const CropRect&) const = default;
};

/// The box of the ink of a finished picture, within the image; nullopt when it draws nothing
/// but the background and backdrop. Requires list.finished.done.
std::optional<Box2> contentBox(const DrawList& list);

/// The whole-pixel rectangle around `content` grown by margin_px on every side (at least one
/// pixel wide and high).
CropRect cropRect(const Box2& content, float margin_px);

/// The rectangle to crop `list` to with margin_px: around its content, or the whole image when
/// it has none.
CropRect cropRectOf(const DrawList& list, float margin_px);

/// `rect` of `image`; pixels outside the image get `background` (alpha 0 when transparent).
Image cropImage(const Image& image, const CropRect& rect, const Color& background,
                bool transparent);

}  // namespace kinviz::render
