#include "render/backends/gl/gl_glyph_atlas.hpp"

#include <algorithm>

namespace kinviz::render {

GlGlyphAtlas::GlGlyphAtlas(const GlFunctions& gl) : gl_(gl) {
  pixels_.assign(std::size_t(kSize) * kSize, 0);
  gl_.GenTextures(1, &texture_);
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, kSize, kSize, 0, GL_RED, GL_UNSIGNED_BYTE,
                 pixels_.data());
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

GlGlyphAtlas::~GlGlyphAtlas() {
  // The owner makes the context current first, or abandons the texture with its context.
  if (texture_ != 0) gl_.DeleteTextures(1, &texture_);
}

void GlGlyphAtlas::beginFrame() {
  glyphs_.clear();
  std::fill_n(pixels_.begin(), std::size_t(used_rows_) * kSize, 0);
  x_ = y_ = row_ = 0;
  dirty_ = used_rows_ > 0;
}

void GlGlyphAtlas::reset() {
  used_rows_ = kSize;
  beginFrame();
}

void GlGlyphAtlas::upload() {
  const int rows = std::max(used_rows_, std::min(kSize, y_ + row_ + 1));
  if (!dirty_ && rows == used_rows_) return;
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (rows > 0)
    gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kSize, rows, GL_RED, GL_UNSIGNED_BYTE,
                      pixels_.data());
  used_rows_ = std::min(kSize, y_ + row_ + 1);
  dirty_ = false;
}

const AtlasGlyph& GlGlyphAtlas::glyph(const FontSet& fonts, FontStyle style, int glyph) {
  const auto key = std::make_pair(static_cast<int>(style), glyph);
  const auto it = glyphs_.find(key);
  if (it != glyphs_.end()) return it->second;
  auto cached = sdf_cache_.find(key);
  if (cached == sdf_cache_.end())
    cached = sdf_cache_.emplace(key, fonts.face(style).sdf(glyph, kGlyphPx, kPadding)).first;
  const GlyphSdf& sdf = cached->second;
  AtlasGlyph g;
  if (sdf.width > 0 && sdf.height > 0) {
    if (x_ + sdf.width + 1 > kSize) {
      x_ = 0;
      y_ += row_ + 1;
      row_ = 0;
    }
    if (y_ + sdf.height + 1 > kSize) throw AtlasFull{};
    for (int y = 0; y < sdf.height; ++y) {
      std::copy_n(sdf.values.data() + std::size_t(y) * sdf.width, sdf.width,
                  pixels_.data() + std::size_t(y_ + y) * kSize + x_);
    }
    dirty_ = true;
    const float inv = 1.0f / float(kSize);
    g = {float(x_) * inv,
         float(y_) * inv,
         float(x_ + sdf.width) * inv,
         float(y_ + sdf.height) * inv,
         float(sdf.x_offset),
         float(sdf.y_offset),
         float(sdf.width),
         float(sdf.height)};
    x_ += sdf.width + 1;
    row_ = std::max(row_, sdf.height);
  }
  return glyphs_.emplace(key, g).first->second;
}

}  // namespace kinviz::render
