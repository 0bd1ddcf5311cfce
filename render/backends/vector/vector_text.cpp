#include "render/backends/vector/vector_drawing.hpp"

#include <cairo-ft.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/text/text_layout.hpp"

namespace kinviz::render::vector_drawing {

// ---------------------------------------------------------------------------------------------
// Fonts: the DejaVu files the raster picture uses, as cairo font faces (made once per process;
// cairo keeps the faces it embeds alive until a document is finished).
// ---------------------------------------------------------------------------------------------

namespace {

const cairo_user_data_key_t kFtFaceKey{};

void doneFace(void* face) {
  FT_Done_Face(static_cast<FT_Face>(face));
}

}  // namespace

CairoFonts& cairoFonts() {
  static std::mutex mutex;
  static CairoFonts* fonts = nullptr;  // lives for the process: cairo may hold its faces
  const std::lock_guard<std::mutex> lock(mutex);
  if (fonts) return *fonts;
  auto made = std::make_unique<CairoFonts>();
  if (FT_Init_FreeType(&made->library) != 0) throw std::runtime_error("vector: FreeType fails");
  for (int i = 0; i < kFontStyleCount; ++i) {
    const std::string& path = made->fonts->face(static_cast<FontStyle>(i)).path();
    FT_Face face = nullptr;
    if (FT_New_Face(made->library, path.c_str(), 0, &face) != 0) {
      throw std::runtime_error("vector: FreeType cannot load '" + path + "'");
    }
    cairo_font_face_t* cf = cairo_ft_font_face_create_for_ft_face(face, 0);
    if (cairo_font_face_set_user_data(cf, &kFtFaceKey, face, doneFace) != CAIRO_STATUS_SUCCESS) {
      cairo_font_face_destroy(cf);
      FT_Done_Face(face);
      throw std::runtime_error("vector: cairo cannot take the font '" + path + "'");
    }
    made->faces[std::size_t(i)] = cf;
  }
  fonts = made.release();
  return *fonts;
}

// ---------------------------------------------------------------------------------------------
// Text
// ---------------------------------------------------------------------------------------------

namespace {

/// Consecutive glyphs of one face and size: one cairo text call.
struct GlyphRun {
  FontStyle style;
  float size_px;
  std::vector<cairo_glyph_t> glyphs;
  std::string utf8;
  std::vector<cairo_text_cluster_t> clusters;
};

std::vector<GlyphRun> glyphRuns(const FinishedLabel& label) {
  std::vector<GlyphRun> runs;
  for (const FinishedGlyph& g : label.glyphs) {
    if (runs.empty() || runs.back().style != g.style || runs.back().size_px != g.size_px) {
      runs.push_back({g.style, g.size_px, {}, {}, {}});
    }
    GlyphRun& run = runs.back();
    run.glyphs.push_back({static_cast<unsigned long>(g.glyph), double(g.x), double(g.y)});
    const std::size_t before = run.utf8.size();
    appendUtf8(run.utf8, g.codepoint);
    run.clusters.push_back({int(run.utf8.size() - before), 1});
  }
  return runs;
}

void selectFont(cairo_t* cr, CairoFonts& fonts, const GlyphRun& run) {
  cairo_set_font_face(cr, fonts.faces[static_cast<std::size_t>(run.style)]);
  cairo_set_font_size(cr, fonts.fonts->face(run.style).emSize(run.size_px));
}

}  // namespace

// The halo (the glyphs grown by the halo radius: a stroke of twice its width along their
// outlines) and the glyphs over it. Translucent text gets its halo filled as one group, so the
// halo does not show through it.
void drawLabel(cairo_t* cr, CairoFonts& fonts, const FinishedLabel& label) {
  const std::vector<GlyphRun> runs = glyphRuns(label);
  const float halo = label.halo_px;
  if (halo > 0.0f && label.halo_color.a > 0.0f) {
    cairo_new_path(cr);
    for (const GlyphRun& run : runs) {
      selectFont(cr, fonts, run);
      cairo_glyph_path(cr, run.glyphs.data(), int(run.glyphs.size()));
    }
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_line_width(cr, 2.0 * halo);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    if (label.color.a >= 1.0f) {
      // The glyphs cover the inner half of the stroke and their inside: one stroke suffices.
      setSource(cr, label.halo_color);
      cairo_stroke(cr);
    } else {
      cairo_push_group(cr);
      setSourceOpaque(cr, label.halo_color);
      cairo_fill_preserve(cr);
      cairo_stroke(cr);
      cairo_pop_group_to_source(cr);
      cairo_paint_with_alpha(cr, label.halo_color.a);
    }
  }
  setSource(cr, label.color);
  for (const GlyphRun& run : runs) {
    selectFont(cr, fonts, run);
    cairo_show_text_glyphs(cr, run.utf8.data(), int(run.utf8.size()), run.glyphs.data(),
                           int(run.glyphs.size()), run.clusters.data(), int(run.clusters.size()),
                           cairo_text_cluster_flags_t(0));
  }
}

}  // namespace kinviz::render::vector_drawing
