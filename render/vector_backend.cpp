#include "render/vector_backend.hpp"

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "render/font.hpp"
#include "render/label_placement.hpp"
#include "render/msaa_regions.hpp"
#include "render/solid_polygons.hpp"
#include "render/text_layout.hpp"

namespace kinviz::render {
namespace {

constexpr int kMaxImageSize = 8192;
constexpr float kHaloPerSize = 0.12f;  // halo radius relative to the font size (as GL)

Color darker(const Color& c, float f) {
  return {c.r * f, c.g * f, c.b * f, c.a};
}

void setSource(cairo_t* cr, const Color& c) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

void setSourceOpaque(cairo_t* cr, const Color& c) {
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
}

// ---------------------------------------------------------------------------------------------
// Fonts: the DejaVu files the raster picture uses, as cairo font faces (made once per process;
// cairo keeps the faces it embeds alive until a document is finished).
// ---------------------------------------------------------------------------------------------

struct CairoFonts {
  FontSet fonts;  // stb_truetype faces: layout metrics and the em size
  FT_Library library = nullptr;
  std::array<cairo_font_face_t*, 4> faces{};
};

const cairo_user_data_key_t kFtFaceKey{};

void doneFace(void* face) {
  FT_Done_Face(static_cast<FT_Face>(face));
}

CairoFonts& cairoFonts() {
  static std::mutex mutex;
  static CairoFonts* fonts = nullptr;  // lives for the process: cairo may hold its faces
  const std::lock_guard<std::mutex> lock(mutex);
  if (fonts) return *fonts;
  auto made = std::make_unique<CairoFonts>();
  if (FT_Init_FreeType(&made->library) != 0) throw std::runtime_error("vector: FreeType fails");
  for (int i = 0; i < 4; ++i) {
    const std::string& path = made->fonts.face(static_cast<FontStyle>(i)).path();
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
// Projection
// ---------------------------------------------------------------------------------------------

struct ScreenPoint {
  Eigen::Vector2f px{0, 0};
  float depth = 0;  // distance from the eye along the view direction
  bool valid = false;
};

class Projector {
 public:
  explicit Projector(const DrawList& list)
      : view_(list.camera.view()),
        view_proj_(list.camera.projectionMatrix(float(list.width) / float(list.height)) * view_),
        width_(float(list.width)),
        height_(float(list.height)) {}

  ScreenPoint operator()(const Eigen::Vector3f& world) const {
    const Eigen::Vector4f clip = view_proj_ * world.homogeneous();
    ScreenPoint p;
    if (!(clip.w() > 1e-6f) || !clip.allFinite()) return p;
    const Eigen::Vector2f ndc = clip.head<2>() / clip.w();
    p.px = {(ndc.x() * 0.5f + 0.5f) * width_, (0.5f - ndc.y() * 0.5f) * height_};
    p.depth = -(view_ * world.homogeneous()).z();
    p.valid = std::abs(p.px.x()) < 1e7f && std::abs(p.px.y()) < 1e7f;
    return p;
  }

 private:
  Eigen::Matrix4f view_, view_proj_;
  float width_, height_;
};

// ---------------------------------------------------------------------------------------------
// Polylines: butt caps, miter joins cut at 2.5 half widths, dashes along the whole length, and
// the fade (alpha from 0 at the first point to the colour's at the last) in steps of 1/64.
// ---------------------------------------------------------------------------------------------

void drawPolyline(cairo_t* cr, const Polyline& line, const Projector& project, float scale) {
  const float width = line.width_px * scale;
  if (!(width > 0.0f)) return;
  std::vector<std::vector<Eigen::Vector2f>> runs(1);
  for (const Eigen::Vector3f& w : line.points) {
    const ScreenPoint p = project(w);
    if (!p.valid) {
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    if (!runs.back().empty() && (runs.back().back() - p.px).norm() < 1e-3f) continue;
    runs.back().push_back(p.px);
  }
  float total = 0;
  for (const auto& run : runs) {
    for (std::size_t i = 1; i < run.size(); ++i) total += (run[i] - run[i - 1]).norm();
  }
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_set_miter_limit(cr, 2.5);
  const double dash = line.dashed ? std::max(line.dash_px * scale, 1.0f) : 0.0;
  float along = 0;
  const auto stroke = [&](const std::vector<Eigen::Vector2f>& pts, float start, float alpha) {
    if (pts.size() < 2) return;
    if (dash > 0) {
      const double pattern[2] = {dash, dash};
      cairo_set_dash(cr, pattern, 2, start);
    } else {
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    cairo_new_path(cr);
    cairo_move_to(cr, pts[0].x(), pts[0].y());
    for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr, pts[i].x(), pts[i].y());
    Color c = line.color;
    c.a = alpha;
    setSource(cr, c);
    cairo_stroke(cr);
  };
  for (const auto& run : runs) {
    if (run.size() < 2) {
      continue;
    }
    if (!line.fade || !(total > 0)) {
      stroke(run, along, line.color.a);
      for (std::size_t i = 1; i < run.size(); ++i) along += (run[i] - run[i - 1]).norm();
      continue;
    }
    // Pieces of about equal alpha; each shares its end point with the next.
    std::vector<Eigen::Vector2f> piece{run[0]};
    float piece_start = along;
    int level = int(std::floor(64.0f * along / total));
    for (std::size_t i = 1; i < run.size(); ++i) {
      const float mid = along + 0.5f * (run[i] - run[i - 1]).norm();
      const int l = int(std::floor(64.0f * mid / total));
      if (l != level && piece.size() > 1) {
        stroke(piece, piece_start, line.color.a * (float(level) + 0.5f) / 64.0f);
        piece = {run[i - 1]};
        piece_start = along;
      }
      level = l;
      piece.push_back(run[i]);
      along += (run[i] - run[i - 1]).norm();
    }
    stroke(piece, piece_start, line.color.a * std::min(1.0f, (float(level) + 0.5f) / 64.0f));
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

// ---------------------------------------------------------------------------------------------
// Arrows and markers: the shapes of the GL shaders' distance fields, filled, with the dark
// outline ring as a stroke under the fill.
// ---------------------------------------------------------------------------------------------

// Fills the current path with `fill` over a ring `outline` wide around it in `ring`; through
// a group when translucent, so the overlap is not blended twice.
void fillWithOutline(cairo_t* cr, const Color& fill, const Color& ring, float outline) {
  const bool group = fill.a < 1.0f || ring.a < 1.0f;
  if (group) cairo_push_group(cr);
  if (outline > 0.0f) {
    cairo_set_line_width(cr, 2.0 * outline);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    setSourceOpaque(cr, ring);
    cairo_stroke_preserve(cr);
  }
  setSourceOpaque(cr, fill);
  cairo_fill(cr);
  if (group) {
    cairo_pop_group_to_source(cr);
    cairo_paint_with_alpha(cr, fill.a);
  }
}

void drawArrow(cairo_t* cr, const Arrow& arrow, const Projector& project, float scale) {
  if (!((arrow.head - arrow.tail).norm() > 0.0f)) return;
  const ScreenPoint t = project(arrow.tail), h = project(arrow.head);
  if (!t.valid || !h.valid) return;
  const Eigen::Vector2f delta = h.px - t.px;
  const float L = delta.norm();
  if (!(L > 0.5f)) return;
  const Eigen::Vector2f e = delta / L, n{-e.y(), e.x()};
  const float sw = std::max(0.5f * arrow.width_px * scale, 0.5f);
  float hl = std::max(arrow.head_px * scale, 1.0f);
  const float max_heads = arrow.double_head ? 1.62f : 1.0f;
  hl = std::min(hl, 0.7f * L / max_heads);
  const float hw = std::max(0.42f * hl, sw + 0.75f * scale);
  const auto at = [&](float u, float v) { return Eigen::Vector2f(t.px + u * e + v * n); };
  cairo_new_path(cr);
  const auto head = [&](float tip) {
    const Eigen::Vector2f a = at(tip, 0), b = at(tip - hl, hw), c = at(tip - hl, -hw);
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
    cairo_line_to(cr, c.x(), c.y());
    cairo_close_path(cr);
  };
  float tip = L;
  head(tip);
  if (arrow.double_head) {
    tip = L - 0.62f * hl;
    head(tip);
  }
  const float shaft_end = std::max(tip - 0.6f * hl, 0.0f);
  if (shaft_end > 0.0f) {
    // Wound like the heads (nonzero fill: the union).
    const Eigen::Vector2f p[4] = {at(0, sw), at(0, -sw), at(shaft_end, -sw), at(shaft_end, sw)};
    cairo_move_to(cr, p[0].x(), p[0].y());
    for (int k = 1; k < 4; ++k) cairo_line_to(cr, p[k].x(), p[k].y());
    cairo_close_path(cr);
  }
  fillWithOutline(cr, arrow.color, darker(arrow.color, 0.35f), 1.0f * scale);
}

void drawMarker(cairo_t* cr, const Marker& marker, const Projector& project, float scale) {
  const ScreenPoint p = project(marker.position);
  if (!p.valid) return;
  const float R = 0.5f * marker.size_px * scale;
  if (!(R > 0.0f)) return;
  const float lw = std::max(0.75f * scale, 0.12f * R);
  const double x = p.px.x(), y = p.px.y();
  const auto circle = [&](double r) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, x, y, r, 0, 2 * M_PI);
    cairo_close_path(cr);
  };
  const auto segment = [&](double dx0, double dy0, double dx1, double dy1) {
    cairo_move_to(cr, x + dx0, y + dy0);
    cairo_line_to(cr, x + dx1, y + dy1);
  };
  cairo_new_path(cr);
  setSource(cr, marker.color);
  switch (marker.shape) {
    case MarkerShape::Dot:
      circle(R);
      fillWithOutline(cr, marker.color, darker(marker.color, 0.35f), 1.0f * scale);
      return;
    case MarkerShape::Circle:
      circle(R - lw);
      cairo_set_line_width(cr, 2.0 * lw);
      cairo_stroke(cr);
      return;
    case MarkerShape::Cross: {
      const double a = 0.7071 * R;
      segment(-a, -a, a, a);
      segment(-a, a, a, -a);
      cairo_set_line_width(cr, 2.0 * lw);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_stroke(cr);
      return;
    }
    case MarkerShape::Icr: {
      const double c = 1.3 * R;
      const bool group = marker.color.a < 1.0f;
      if (group) cairo_push_group(cr);
      setSourceOpaque(cr, marker.color);
      circle(R - lw);
      segment(-c, 0, c, 0);
      segment(0, -c, 0, c);
      cairo_set_line_width(cr, 2.0 * lw);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_stroke(cr);
      if (group) {
        cairo_pop_group_to_source(cr);
        cairo_paint_with_alpha(cr, marker.color.a);
      }
      return;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Text
// ---------------------------------------------------------------------------------------------

/// Where one text of the list goes (the laid-out glyphs and the baseline origin in pixels).
struct PlacedText {
  TextLayout layout;
  Eigen::Vector2f origin{0, 0};
  bool visible = false;
};

void appendUtf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6));
    out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18));
    out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  }
}

/// Consecutive glyphs of one face and size: one cairo text call.
struct GlyphRun {
  FontStyle style;
  float size_px;
  std::vector<cairo_glyph_t> glyphs;
  std::string utf8;
  std::vector<cairo_text_cluster_t> clusters;
};

std::vector<GlyphRun> glyphRuns(const PlacedText& text) {
  std::vector<GlyphRun> runs;
  for (const PlacedGlyph& g : text.layout.glyphs) {
    if (runs.empty() || runs.back().style != g.style || runs.back().size_px != g.size_px) {
      runs.push_back({g.style, g.size_px, {}, {}, {}});
    }
    GlyphRun& run = runs.back();
    run.glyphs.push_back({static_cast<unsigned long>(g.glyph), double(text.origin.x() + g.x),
                          double(text.origin.y() + g.y)});
    const std::size_t before = run.utf8.size();
    appendUtf8(run.utf8, g.codepoint);
    run.clusters.push_back({int(run.utf8.size() - before), 1});
  }
  return runs;
}

void selectFont(cairo_t* cr, CairoFonts& fonts, const GlyphRun& run) {
  cairo_set_font_face(cr, fonts.faces[static_cast<std::size_t>(run.style)]);
  cairo_set_font_size(cr, fonts.fonts.face(run.style).emSize(run.size_px));
}

// The halo (the glyphs grown by the halo radius: a stroke of twice its width along their
// outlines) and the glyphs over it. Translucent text gets its halo filled as one group, so the
// halo does not show through it.
void drawText(cairo_t* cr, CairoFonts& fonts, const Text& text, const PlacedText& placed,
              float scale) {
  if (!placed.visible) return;
  const std::vector<GlyphRun> runs = glyphRuns(placed);
  const float halo = kHaloPerSize * text.size_px * scale;
  if (text.halo && halo > 0.0f && text.halo_color.a > 0.0f) {
    cairo_new_path(cr);
    for (const GlyphRun& run : runs) {
      selectFont(cr, fonts, run);
      cairo_glyph_path(cr, run.glyphs.data(), int(run.glyphs.size()));
    }
    cairo_set_line_width(cr, 2.0 * halo);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    if (text.color.a >= 1.0f) {
      // The glyphs cover the inner half of the stroke and their inside: one stroke suffices.
      setSource(cr, text.halo_color);
      cairo_stroke(cr);
    } else {
      cairo_push_group(cr);
      setSourceOpaque(cr, text.halo_color);
      cairo_fill_preserve(cr);
      cairo_stroke(cr);
      cairo_pop_group_to_source(cr);
      cairo_paint_with_alpha(cr, text.halo_color.a);
    }
  }
  setSource(cr, text.color);
  for (const GlyphRun& run : runs) {
    selectFont(cr, fonts, run);
    cairo_show_text_glyphs(cr, run.utf8.data(), int(run.utf8.size()), run.glyphs.data(),
                           int(run.glyphs.size()), run.clusters.data(), int(run.clusters.size()),
                           cairo_text_cluster_flags_t(0));
  }
}

// Label positions computed here from the draw list as the GL renderer computes them (layout,
// kept inside the image, moved off other labels, arrows and markers), for draw lists that do
// not carry finished positions yet.
std::vector<PlacedText> placeTextsFromDrawList(const DrawList& list, const FontSet& fonts,
                                               const Projector& project) {
  const float scale = list.scale;
  std::vector<PlacedText> plans(list.texts.size());
  std::vector<LabelBox> boxes;
  std::vector<std::size_t> owner;
  const auto labelled = [&](const Eigen::Vector3f& anchor) {
    for (std::size_t k = 0; k < list.arrows.size(); ++k) {
      const Arrow& a = list.arrows[k];
      if (anchor == a.head || anchor == 0.5f * (a.tail + a.head)) return int(k);
    }
    for (std::size_t k = 0; k < list.markers.size(); ++k) {
      if (anchor == list.markers[k].position) return int(list.arrows.size() + k);
    }
    return -1;
  };
  for (std::size_t i = 0; i < list.texts.size(); ++i) {
    const Text& text = list.texts[i];
    PlacedText& plan = plans[i];
    const float size = text.size_px * scale;
    if (!(size > 0.0f) || text.spans.empty()) continue;
    Eigen::Vector2f origin;
    if (text.screen_space) {
      origin = text.anchor.head<2>();
    } else {
      const ScreenPoint p = project(text.anchor);
      if (!p.valid) continue;
      origin = p.px;
    }
    origin += text.offset_px * scale;
    plan.layout = layoutText(text.spans, size, text.align, fonts);
    const TextLayout& layout = plan.layout;
    if (layout.glyphs.empty()) continue;
    const float margin = (text.halo ? kHaloPerSize * size : 0.0f) + 1.0f;
    const auto inside = [](float lo, float hi, float pos, float limit) {
      if (pos + hi > limit) pos = limit - hi;
      if (pos + lo < 0) pos = -lo;
      return pos;
    };
    origin.x() =
        inside(layout.ink_x0 - margin, layout.ink_x1 + margin, origin.x(), float(list.width));
    origin.y() =
        inside(layout.ink_y0 - margin, layout.ink_y1 + margin, origin.y(), float(list.height));
    plan.origin = origin;
    plan.visible = true;
    boxes.push_back({{origin.x() + layout.ink_x0 - margin, origin.y() + layout.ink_y0 - margin,
                      origin.x() + layout.ink_x1 + margin, origin.y() + layout.ink_y1 + margin},
                     !text.screen_space,
                     text.screen_space ? -1 : labelled(text.anchor)});
    owner.push_back(i);
  }
  LabelObstacles o;
  for (std::size_t k = 0; k < list.arrows.size(); ++k) {
    const Arrow& arrow = list.arrows[k];
    const ScreenPoint t = project(arrow.tail), h = project(arrow.head);
    if (!t.valid || !h.valid) continue;
    const Eigen::Vector2f delta = h.px - t.px;
    const float L = delta.norm();
    if (!(L > 0.5f)) continue;
    const float sw = std::max(0.5f * arrow.width_px * scale, 0.5f);
    const float hl = std::min(std::max(arrow.head_px * scale, 1.0f), 0.7f * L);
    o.segments.push_back({t.px, h.px, sw + scale, int(k)});
    o.discs.push_back({h.px - 0.5f * hl * delta / L, 0.5f * hl, int(k)});
  }
  for (std::size_t k = 0; k < list.markers.size(); ++k) {
    const Marker& marker = list.markers[k];
    const ScreenPoint p = project(marker.position);
    const float r = 0.5f * marker.size_px * scale;
    if (p.valid && r > 0.0f) o.discs.push_back({p.px, r + scale, int(list.arrows.size() + k)});
  }
  for (const Mesh& mesh : list.meshes) {
    if (!isDrawable(mesh) || mesh.color.a < 1.0f) continue;
    const auto [lo, hi] = localBounds(mesh);
    std::vector<Eigen::Vector2f> corners;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3f local{(c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                                  (c & 4) ? hi.z() : lo.z()};
      const ScreenPoint p = project(mesh.pose * local);
      if (!p.valid) break;
      corners.push_back(p.px);
    }
    if (corners.size() == 8) o.solids.push_back(convexHull(std::move(corners)));
  }
  const std::vector<Eigen::Vector2f> shifts = placeLabels(boxes, o, list.width, list.height);
  for (std::size_t k = 0; k < owner.size(); ++k) plans[owner[k]].origin += shifts[k];
  return plans;
}

// ---------------------------------------------------------------------------------------------
// Solids and the depth-tested lines among them
// ---------------------------------------------------------------------------------------------

// A convex polygon grown by `delta` pixels on every side (edges moved outwards, corners
// mitred up to 4 delta). Repeated corners are dropped first.
std::vector<Eigen::Vector2f> grown(const std::vector<Eigen::Vector2f>& points, float delta) {
  std::vector<Eigen::Vector2f> p;
  for (const Eigen::Vector2f& q : points) {
    if (p.empty() || (q - p.back()).squaredNorm() > 1e-8f) p.push_back(q);
  }
  while (p.size() > 1 && (p.front() - p.back()).squaredNorm() <= 1e-8f) p.pop_back();
  const std::size_t n = p.size();
  if (n < 3) return p;
  float area = 0;  // orientation: the outward normal of an edge is on the side away from it
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f& a = p[i];
    const Eigen::Vector2f& b = p[(i + 1) % n];
    area += a.x() * b.y() - b.x() * a.y();
  }
  const float sign = area >= 0 ? 1.0f : -1.0f;
  std::vector<Eigen::Vector2f> normals(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f e = (p[(i + 1) % n] - p[i]).normalized();
    normals[i] = sign * Eigen::Vector2f(e.y(), -e.x());
  }
  std::vector<Eigen::Vector2f> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f& n1 = normals[(i + n - 1) % n];
    const Eigen::Vector2f& n2 = normals[i];
    const float c = 1.0f + n1.dot(n2);
    Eigen::Vector2f offset =
        c > 1e-3f ? Eigen::Vector2f((n1 + n2) * (delta / c)) : Eigen::Vector2f(n2 * delta);
    const float len = offset.norm();
    if (len > 4.0f * delta) offset *= 4.0f * delta / len;
    out[i] = p[i] + offset;
  }
  return out;
}

// Fills one face. An opaque face is grown by a third of a pixel, under the faces drawn after
// it, which closes the anti-aliasing seams between neighbouring faces.
void fillPolygon(cairo_t* cr, const ShadedPolygon& poly) {
  const bool opaque = poly.color.a >= 1.0f;
  const std::vector<Eigen::Vector2f> points = opaque ? grown(poly.points, 0.33f) : poly.points;
  if (points.size() < 3) return;
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x(), points[0].y());
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x(), points[i].y());
  cairo_close_path(cr);
  if (poly.gradient) {
    cairo_pattern_t* gradient =
        cairo_pattern_create_linear(poly.from.x(), poly.from.y(), poly.to.x(), poly.to.y());
    const Color& a = poly.from_color;
    const Color& b = poly.to_color;
    cairo_pattern_add_color_stop_rgba(gradient, 0, a.r, a.g, a.b, a.a);
    cairo_pattern_add_color_stop_rgba(gradient, 1, b.r, b.g, b.b, b.a);
    cairo_set_source(cr, gradient);
    cairo_fill(cr);
    cairo_pattern_destroy(gradient);
  } else {
    setSource(cr, poly.color);
    cairo_fill(cr);
  }
}

// The faces of the solids (in their back-to-front order) and the depth-tested polylines (grid,
// traces) among them: a polyline goes before the first face nearer to the eye than its middle
// point, so a grid behind the bodies stays under them, a trace in a body's plane passes under
// the body's front and an ICR ray lifted towards the eye goes over it.
void drawSolidsAndLines(cairo_t* cr, const DrawList& list, const Projector& project) {
  const std::vector<ShadedPolygon> polygons = shadedSolids(list);
  std::vector<std::pair<std::size_t, std::size_t>> lines;  // (before polygon, polyline)
  for (std::size_t i = 0; i < list.polylines.size(); ++i) {
    const Polyline& line = list.polylines[i];
    if (line.on_top || line.points.empty()) continue;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& p : line.points) centre += p;
    const ScreenPoint c = project(centre / float(line.points.size()));
    std::size_t before = 0;
    while (before < polygons.size() && !(c.valid && polygons[before].depth < c.depth)) ++before;
    lines.emplace_back(before, i);
  }
  std::stable_sort(lines.begin(), lines.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::size_t next = 0;
  for (std::size_t k = 0; k <= polygons.size(); ++k) {
    for (; next < lines.size() && lines[next].first == k; ++next) {
      drawPolyline(cr, list.polylines[lines[next].second], project, list.scale);
    }
    if (k < polygons.size()) fillPolygon(cr, polygons[k]);
  }
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(closure);
  out->insert(out->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

}  // namespace

const char* vectorFormatName(VectorFormat format) {
  return format == VectorFormat::Svg ? "svg" : "pdf";
}

std::vector<std::uint8_t> renderVector(const DrawList& list, const VectorOptions& options) {
  if (list.width < 1 || list.height < 1 || list.width > kMaxImageSize ||
      list.height > kMaxImageSize) {
    throw std::invalid_argument("vector: image size " + std::to_string(list.width) + " x " +
                                std::to_string(list.height) + " is out of range (expected 1.." +
                                std::to_string(kMaxImageSize) + " in each direction)");
  }
  if (!(list.scale > 0.0f) || !std::isfinite(list.scale)) {
    throw std::invalid_argument("vector: draw list scale must be a positive number, got " +
                                std::to_string(list.scale));
  }
  if (!(options.dpi > 0.0) || !std::isfinite(options.dpi)) {
    throw std::invalid_argument("vector: dpi must be a positive number, got " +
                                std::to_string(options.dpi));
  }
  CairoFonts* fonts = list.texts.empty() ? nullptr : &cairoFonts();
  std::vector<std::uint8_t> bytes;
  const double points_per_px = 72.0 / options.dpi;
  const double w_pt = list.width * points_per_px, h_pt = list.height * points_per_px;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      options.format == VectorFormat::Svg
          ? cairo_svg_surface_create_for_stream(appendBytes, &bytes, w_pt, h_pt)
          : cairo_pdf_surface_create_for_stream(appendBytes, &bytes, w_pt, h_pt));
  if (options.format == VectorFormat::Svg) {
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PT);
  } else {
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "kinviz");
  }
  {
    std::unique_ptr<cairo_t, ContextDeleter> context(cairo_create(surface.get()));
    cairo_t* cr = context.get();
    cairo_scale(cr, points_per_px, points_per_px);
    cairo_font_options_t* font_options = cairo_font_options_create();
    cairo_font_options_set_hint_style(font_options, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(font_options, CAIRO_HINT_METRICS_OFF);
    cairo_set_font_options(cr, font_options);
    cairo_font_options_destroy(font_options);

    if (!list.transparent) {
      setSource(cr, list.background);
      cairo_rectangle(cr, 0, 0, list.width, list.height);
      cairo_fill(cr);
    }
    const Projector project(list);
    drawSolidsAndLines(cr, list, project);
    for (const Polyline& p : list.polylines) {
      if (p.on_top) drawPolyline(cr, p, project, list.scale);
    }
    for (const Arrow& a : list.arrows) drawArrow(cr, a, project, list.scale);
    for (const Marker& m : list.markers) drawMarker(cr, m, project, list.scale);
    if (fonts) {
      const std::vector<PlacedText> placed = placeTextsFromDrawList(list, fonts->fonts, project);
      for (std::size_t i = 0; i < list.texts.size(); ++i) {
        drawText(cr, *fonts, list.texts[i], placed[i], list.scale);
      }
    }
    const cairo_status_t status = cairo_status(cr);
    if (status != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error(std::string("vector: cairo fails drawing: ") +
                               cairo_status_to_string(status));
    }
  }
  cairo_surface_finish(surface.get());
  const cairo_status_t status = cairo_surface_status(surface.get());
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("vector: cairo fails writing the ") +
                             vectorFormatName(options.format) + ": " +
                             cairo_status_to_string(status));
  }
  return bytes;
}

}  // namespace kinviz::render
