#pragma once
// The glyph atlas of the GL renderer: one single-channel texture holding the signed distance
// fields (font.hpp) of the glyphs a frame draws. It is laid out afresh for every draw list, in
// the order its labels use the glyphs, so the picture depends on the draw list alone and not
// on what the renderer drew before (frame ranges and fresh renderers give the same bytes as
// one long run). Distance fields are cached on the CPU, so a frame only copies them into place
// and uploads the rows it uses.

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "render/backends/gl/gl_loader.hpp"
#include "render/text/font.hpp"

namespace kinviz::render {

/// Where a glyph's distance field sits in the atlas.
struct AtlasGlyph {
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;  ///< atlas texture coordinates
  float x_offset = 0, y_offset = 0;      ///< top-left corner relative to the pen, atlas pixels
  float width = 0, height = 0;           ///< atlas pixels; 0: nothing to draw (a space)
};

/// Thrown by GlGlyphAtlas::glyph when a frame needs more glyphs than the atlas holds.
struct AtlasFull {};

class GlGlyphAtlas {
 public:
  static constexpr int kSize = 2048;        ///< atlas width and height in pixels
  static constexpr float kGlyphPx = 48.0f;  ///< distance fields are rasterised at this size
  static constexpr int kPadding = 10;       ///< distance range outside the outline, pixels

  /// Creates the texture in the current context of `gl`.
  explicit GlGlyphAtlas(const GlFunctions& gl);
  ~GlGlyphAtlas();
  GlGlyphAtlas(const GlGlyphAtlas&) = delete;
  GlGlyphAtlas& operator=(const GlGlyphAtlas&) = delete;

  /// Starts a frame: the atlas is empty again.
  void beginFrame();
  /// Starts the frame again after AtlasFull, clearing the whole texture.
  void reset();
  /// The glyph of `style` in the atlas, added on first use this frame; throws AtlasFull.
  const AtlasGlyph& glyph(const FontSet& fonts, FontStyle style, int glyph);
  /// Uploads the rows this frame changed.
  void upload();
  GLuint texture() const { return texture_; }
  /// Forgets the texture without deleting it (its context is gone, and its objects with it).
  void abandon() { texture_ = 0; }

 private:
  const GlFunctions& gl_;
  GLuint texture_ = 0;
  std::vector<std::uint8_t> pixels_;
  std::map<std::pair<int, int>, AtlasGlyph> glyphs_;  ///< (style, glyph index), this frame
  std::map<std::pair<int, int>, GlyphSdf> sdf_cache_;
  int x_ = 0, y_ = 0, row_ = 0;
  int used_rows_ = 0;  ///< rows of pixels_ that the previous frame wrote
  bool dirty_ = false;
};

}  // namespace kinviz::render
