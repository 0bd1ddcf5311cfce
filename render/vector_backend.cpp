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
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "render/font.hpp"
#include "render/picture.hpp"
#include "render/solid_facet_merge.hpp"
#include "render/solid_polygons.hpp"

namespace kinviz::render {
namespace {

constexpr int kMaxImageSize = 8192;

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
  const FontSet* fonts = &defaultFonts();  // the faces of the layout: file names, em size
  FT_Library library = nullptr;
  std::array<cairo_font_face_t*, kFontStyleCount> faces{};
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
// Polylines: butt caps, miter joins cut at 2.5 half widths, dashes along the whole length, and
// the fade (alpha from 0 at the first point to the colour's at the last) in steps of 1/64.
// ---------------------------------------------------------------------------------------------

void drawPolyline(cairo_t* cr, const ScreenPolyline& line) {
  if (!(line.half_width > 0.0f)) return;
  cairo_set_line_width(cr, 2.0 * line.half_width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_set_miter_limit(cr, 2.5);
  const double dash = line.dash_px;
  // Strokes points [first, last] of a run, dashes counted from `start` along the line.
  const auto stroke = [&](const std::vector<Eigen::Vector2f>& px, std::size_t first,
                          std::size_t last, float start, float alpha) {
    if (last <= first) return;
    if (!line.dash_pattern.empty()) {
      const std::vector<double> pattern(line.dash_pattern.begin(), line.dash_pattern.end());
      cairo_set_dash(cr, pattern.data(), int(pattern.size()), start);
    } else if (dash > 0) {
      const double pattern[2] = {dash, dash};
      cairo_set_dash(cr, pattern, 2, start);
    } else {
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    cairo_new_path(cr);
    cairo_move_to(cr, px[first].x(), px[first].y());
    for (std::size_t i = first + 1; i <= last; ++i) cairo_line_to(cr, px[i].x(), px[i].y());
    Color c = line.color;
    c.a = alpha;
    setSource(cr, c);
    cairo_stroke(cr);
  };
  const float total = line.length;
  for (const ScreenPolyline::Run& run : line.runs) {
    const std::size_t n = run.px.size();
    if (n < 2) continue;
    if (!line.fade || !(total > 0)) {
      stroke(run.px, 0, n - 1, run.along[0], line.color.a);
      continue;
    }
    // The fade in pieces of about equal alpha (64 steps); each shares its end with the next.
    const auto level = [&](std::size_t i) {
      const float mid = 0.5f * (run.along[i] + run.along[i + 1]);
      return std::min(63, int(std::floor(64.0f * mid / total)));
    };
    std::size_t first = 0;
    int current = level(0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const int l = level(i);
      if (l == current) continue;
      stroke(run.px, first, i, run.along[first], line.color.a * (float(current) + 0.5f) / 64.0f);
      first = i;
      current = l;
    }
    stroke(run.px, first, n - 1, run.along[first], line.color.a * (float(current) + 0.5f) / 64.0f);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

void drawLeader(cairo_t* cr, const LeaderLine& leader) {
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_line_width(cr, 2.0 * leader.half_width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_new_path(cr);
  cairo_move_to(cr, leader.from.x(), leader.from.y());
  cairo_line_to(cr, leader.to.x(), leader.to.y());
  setSource(cr, leader.color);
  cairo_stroke(cr);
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

void drawArrow(cairo_t* cr, const ScreenArrow& arrow) {
  if (!arrow.visible || arrow.outline.size() < 3) return;
  cairo_new_path(cr);
  cairo_move_to(cr, arrow.outline[0].x(), arrow.outline[0].y());
  for (std::size_t i = 1; i < arrow.outline.size(); ++i) {
    cairo_line_to(cr, arrow.outline[i].x(), arrow.outline[i].y());
  }
  cairo_close_path(cr);
  fillWithOutline(cr, arrow.fill, arrow.outline_color, arrow.outline_px);
}

void drawMarker(cairo_t* cr, const ScreenMarker& marker) {
  if (!marker.visible || !(marker.radius > 0.0f)) return;
  const float R = marker.radius, lw = marker.line_half_width;
  const double x = marker.centre.x(), y = marker.centre.y();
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
  if (marker.shape == MarkerShape::Dot) {
    circle(R);
    fillWithOutline(cr, marker.fill, marker.outline_color, marker.outline_px);
    return;
  }
  // The strokes as one group, so where they cross they are blended once.
  const bool group = marker.fill.a < 1.0f;
  if (group) cairo_push_group(cr);
  setSourceOpaque(cr, marker.fill);
  if (marker.shape == MarkerShape::CentreOfMass) {
    // The two filled quarters (x y < 0: upper right and lower left, y down), then the ring.
    for (const double start : {-0.5 * M_PI, 0.5 * M_PI}) {
      cairo_move_to(cr, x, y);
      cairo_arc(cr, x, y, R, start, start + 0.5 * M_PI);
      cairo_close_path(cr);
    }
    cairo_fill(cr);
    circle(R - lw);
  }
  if (marker.shape == MarkerShape::Circle || marker.shape == MarkerShape::Icr) circle(R - lw);
  if (marker.shape == MarkerShape::Cross) {
    const double a = 0.7071 * R;
    segment(-a, -a, a, a);
    segment(-a, a, a, -a);
  } else if (marker.shape == MarkerShape::Icr) {
    const double c = 1.3 * R;
    segment(-c, 0, c, 0);
    segment(0, -c, 0, c);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_line_width(cr, 2.0 * lw);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_stroke(cr);
  if (group) {
    cairo_pop_group_to_source(cr);
    cairo_paint_with_alpha(cr, marker.fill.a);
  }
}

// ---------------------------------------------------------------------------------------------
// Text
// ---------------------------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------------------------
// Solids and the depth-tested lines among them
// ---------------------------------------------------------------------------------------------

// A convex polygon grown by `delta` pixels across its inner edges (edges on the outline stay:
// the silhouette keeps its exact place). Repeated corners are dropped first.
std::vector<Eigen::Vector2f> grown(const std::vector<Eigen::Vector2f>& points,
                                   const std::vector<char>& inner, float delta) {
  std::vector<Eigen::Vector2f> p;
  std::vector<char> flag;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool in = i < inner.size() && inner[i];
    if (!p.empty() && (points[i] - p.back()).squaredNorm() <= 1e-8f) {
      flag.back() = in;  // the zero-length edge goes; the next one leaves from here
      continue;
    }
    p.push_back(points[i]);
    flag.push_back(in);
  }
  while (p.size() > 1 && (p.front() - p.back()).squaredNorm() <= 1e-8f) {
    p.pop_back();
    flag.pop_back();
  }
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
    // The corner moves so that the edge before it moves out by d1 and the edge after it by d2.
    const std::size_t h = (i + n - 1) % n;
    const Eigen::Vector2f& n1 = normals[h];
    const Eigen::Vector2f& n2 = normals[i];
    const float d1 = flag[h] ? delta : 0.0f, d2 = flag[i] ? delta : 0.0f;
    const float det = n1.x() * n2.y() - n1.y() * n2.x();
    Eigen::Vector2f offset;
    if (std::abs(det) > 1e-3f) {
      offset = {(d1 * n2.y() - d2 * n1.y()) / det, (n1.x() * d2 - n2.x() * d1) / det};
    } else {
      offset = n2 * std::max(d1, d2);  // (nearly) straight on
    }
    const float len = offset.norm();
    if (len > 4.0f * delta) offset *= 4.0f * delta / len;
    out[i] = p[i] + offset;
  }
  return out;
}

// Fills the current path with `pattern` coloured by `stops`, and releases the pattern.
void fillGradient(cairo_t* cr, cairo_pattern_t* pattern, const std::vector<GradientStop>& stops) {
  for (const GradientStop& s : stops) {
    const Color& c = s.color;
    cairo_pattern_add_color_stop_rgba(pattern, s.offset, c.r, c.g, c.b, c.a);
  }
  cairo_set_source(cr, pattern);
  cairo_fill(cr);
  cairo_pattern_destroy(pattern);
}

// Fills the current path with a radial gradient (sphere_gradient.hpp): in pattern
// coordinates from its focus (radius 0) to its circle, placed by its pixels <- pattern map.
void fillRadial(cairo_t* cr, const RadialGradient& g) {
  cairo_pattern_t* pattern = cairo_pattern_create_radial(g.focus.x(), g.focus.y(), 0.0,
                                                         g.centre.x(), g.centre.y(), g.radius);
  const Eigen::Matrix2f inv = g.linear.inverse();
  const Eigen::Vector2f shift = -(inv * g.offset);
  cairo_matrix_t m;  // user (pixels) -> pattern
  cairo_matrix_init(&m, inv(0, 0), inv(1, 0), inv(0, 1), inv(1, 1), shift.x(), shift.y());
  cairo_pattern_set_matrix(pattern, &m);
  cairo_pattern_set_extend(pattern, CAIRO_EXTEND_PAD);
  fillGradient(cr, pattern, g.stops);
}

// Fills one face. An opaque face is grown by a third of a pixel across its inner edges, under
// the faces drawn after it, which closes the anti-aliasing seams between neighbouring faces.
void fillPolygon(cairo_t* cr, const ShadedPolygon& poly) {
  const bool opaque = poly.color.a >= 1.0f;
  const std::vector<Eigen::Vector2f> points =
      opaque ? grown(poly.points, poly.inner_edge, 0.33f) : poly.points;
  if (points.size() < 3) return;
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x(), points[0].y());
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x(), points[i].y());
  cairo_close_path(cr);
  if (poly.radial) {
    fillRadial(cr, *poly.radial);
  } else if (poly.gradient) {
    cairo_pattern_t* gradient =
        cairo_pattern_create_linear(poly.from.x(), poly.from.y(), poly.to.x(), poly.to.y());
    const Color& a = poly.from_color;
    const Color& b = poly.to_color;
    if (poly.stops.empty()) {
      cairo_pattern_add_color_stop_rgba(gradient, 0, a.r, a.g, a.b, a.a);
      cairo_pattern_add_color_stop_rgba(gradient, 1, b.r, b.g, b.b, b.a);
    }
    fillGradient(cr, gradient, poly.stops);
  } else {
    setSource(cr, poly.color);
    cairo_fill(cr);
  }
}

// The faces of the solids (in their back-to-front order) and the depth-tested polylines (grid,
// traces) among them: a polyline goes before the first face nearer to the eye than its middle
// point, so a grid behind the bodies stays under them, a trace in a body's plane passes under
// the body's front and an ICR ray lifted towards the eye goes over it.
void drawSolidsAndLines(cairo_t* cr, const DrawList& list) {
  const std::vector<ShadedPolygon> polygons =
      mergeSolidFacets(shadedSolids(list, SphereFill::Radial));
  const Eigen::Matrix4f view = list.camera.view();
  std::vector<std::pair<std::size_t, std::size_t>> lines;  // (before polygon, polyline)
  for (std::size_t i = 0; i < list.finished.polylines.size() && i < list.polylines.size(); ++i) {
    const Polyline& line = list.polylines[i];
    if (list.finished.polylines[i].on_top || line.points.empty()) continue;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& p : line.points) centre += p;
    const float depth = -(view * (centre / float(line.points.size())).homogeneous()).z();
    std::size_t before = 0;
    while (before < polygons.size() && !(polygons[before].depth < depth)) ++before;
    lines.emplace_back(before, i);
  }
  std::stable_sort(lines.begin(), lines.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::size_t next = 0;
  for (std::size_t k = 0; k <= polygons.size(); ++k) {
    for (; next < lines.size() && lines[next].first == k; ++next) {
      drawPolyline(cr, list.finished.polylines[lines[next].second]);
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

namespace {

// The list to draw: `given` when it has been through the finishing pass, else a finished copy
// (as a still). Throws std::invalid_argument for a size or scale out of range.
const DrawList& finishedList(const DrawList& given, std::optional<DrawList>& copy) {
  const DrawList& list = finishedOrCopy(given, copy);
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
  return list;
}

// A cairo context on `surface`, `units_per_px` surface units per pixel of the pictures, with
// the font and anti-aliasing settings of every kinviz drawing (`raster`: sets the
// anti-aliasing of the pixels; documents keep cairo's defaults and stay vectors).
std::unique_ptr<cairo_t, ContextDeleter> pictureContext(cairo_surface_t* surface,
                                                        double units_per_px, bool raster) {
  std::unique_ptr<cairo_t, ContextDeleter> context(cairo_create(surface));
  cairo_t* cr = context.get();
  cairo_scale(cr, units_per_px, units_per_px);
  // Text: unhinted outlines at their exact positions; in pixels with grey coverage (no
  // sub-pixel colour), shapes with cairo's analytic coverage anti-aliasing.
  cairo_font_options_t* font_options = cairo_font_options_create();
  cairo_font_options_set_hint_style(font_options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(font_options, CAIRO_HINT_METRICS_OFF);
  if (raster) {
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_GOOD);
    cairo_font_options_set_antialias(font_options, CAIRO_ANTIALIAS_GRAY);
  }
  cairo_set_font_options(cr, font_options);
  cairo_font_options_destroy(font_options);
  return context;
}

void checkStatus(cairo_t* cr) {
  const cairo_status_t status = cairo_status(cr);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("vector: cairo fails drawing: ") +
                             cairo_status_to_string(status));
  }
}

// Draws the finished picture of `list` with `cr` (its pixel (0, 0) at the context's origin).
// The one drawing code of every cairo surface, document or image, and of every panel.
void drawPicture(cairo_t* cr, const DrawList& list) {
  const FinishedPicture& fin = list.finished;
  CairoFonts* fonts = fin.labels.empty() ? nullptr : &cairoFonts();
  if (!list.transparent) {
    setSource(cr, list.background);
    cairo_rectangle(cr, 0, 0, list.width, list.height);
    cairo_fill(cr);
  }
  // The order of the GL picture: solids with the depth-tested lines among them, then the
  // lines drawn on top, arrows, markers, leader lines and labels.
  drawSolidsAndLines(cr, list);
  for (const ScreenPolyline& p : fin.polylines) {
    if (p.on_top) drawPolyline(cr, p);
  }
  for (const ScreenArrow& a : fin.arrows) drawArrow(cr, a);
  for (const ScreenMarker& m : fin.markers) drawMarker(cr, m);
  for (const LeaderLine& l : fin.leaders) drawLeader(cr, l);
  if (fonts) {
    for (const FinishedLabel& label : fin.labels) drawLabel(cr, *fonts, label);
  }
  checkStatus(cr);
}

// A crop rectangle of a size the backends draw.
void checkCrop(const CropRect& crop) {
  if (crop.width < 1 || crop.height < 1 || crop.width > kMaxImageSize ||
      crop.height > kMaxImageSize) {
    throw std::invalid_argument("vector: crop size " + std::to_string(crop.width) + " x " +
                                std::to_string(crop.height) + " is out of range (expected 1.." +
                                std::to_string(kMaxImageSize) + " in each direction)");
  }
}

// The rectangle `crop` of the picture of `list`, its top-left at the surface's origin. A crop
// beyond the picture shows background there, as a cropped GL image does.
void drawPicture(cairo_surface_t* surface, const DrawList& list, double units_per_px, bool raster,
                 const CropRect& crop) {
  const auto context = pictureContext(surface, units_per_px, raster);
  cairo_t* cr = context.get();
  cairo_translate(cr, -crop.x, -crop.y);
  if (!list.transparent) {
    // The part of the crop outside the picture (the picture draws its own background).
    setSource(cr, list.background);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
    cairo_rectangle(cr, crop.x, crop.y, crop.width, crop.height);
    cairo_rectangle(cr, 0, 0, list.width, list.height);
    cairo_fill(cr);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  }
  cairo_rectangle(cr, 0, 0, list.width, list.height);
  cairo_clip(cr);
  drawPicture(cr, list);
}

// The composition: its background, each panel clipped to its rectangle, the overlay.
void drawComposition(cairo_surface_t* surface, const Composition& c, double units_per_px,
                     bool raster) {
  const auto context = pictureContext(surface, units_per_px, raster);
  cairo_t* cr = context.get();
  if (!c.transparent) {
    setSource(cr, c.background);
    cairo_rectangle(cr, 0, 0, c.width, c.height);
    cairo_fill(cr);
  }
  for (const CompositionPanel& p : c.panels) {
    cairo_save(cr);
    cairo_translate(cr, p.rect.x, p.rect.y);
    cairo_rectangle(cr, 0, 0, p.rect.w, p.rect.h);
    cairo_clip(cr);
    drawPicture(cr, p.list);
    cairo_restore(cr);
  }
  drawPicture(cr, c.overlay);
}

// Checks a composition's size and that its lists are finished; throws std::invalid_argument.
void checkComposition(const Composition& c) {
  if (c.width < 1 || c.height < 1 || c.width > kMaxImageSize || c.height > kMaxImageSize)
    throw std::invalid_argument("vector: composition size " + std::to_string(c.width) + " x " +
                                std::to_string(c.height) + " is out of range");
  const auto check = [](const DrawList& l) {
    if (!l.finished.done)
      throw std::invalid_argument("vector: a composition's lists must be finished first");
  };
  for (const CompositionPanel& p : c.panels) {
    check(p.list);
    if (p.list.width != p.rect.w || p.list.height != p.rect.h)
      throw std::invalid_argument("vector: a panel's list is not the size of its rectangle");
  }
  check(c.overlay);
}

// cairo's ARGB32: one native-endian 32-bit word per pixel, alpha in the top byte, colour
// premultiplied -> straight-alpha RGBA bytes, as the GL path reads back (alpha 0: black).
Image imageOf(cairo_surface_t* surface, int width, int height) {
  cairo_surface_flush(surface);
  Image out(width, height);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + std::size_t(y) * stride);
    std::uint8_t* p = out.pixel(0, y);
    for (int x = 0; x < width; ++x, p += 4) {
      const std::uint32_t argb = row[x];
      const unsigned a = argb >> 24;
      const unsigned c[3] = {(argb >> 16) & 0xFFu, (argb >> 8) & 0xFFu, argb & 0xFFu};
      p[3] = std::uint8_t(a);
      if (a == 255) {
        for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(c[k]);
      } else if (a != 0) {
        for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::min(255u, (c[k] * 255u + a / 2) / a));
      }  // a == 0: Image starts as zeros
    }
  }
  return out;
}

std::unique_ptr<cairo_surface_t, SurfaceDeleter> imageSurface(int width, int height) {
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("vector: cairo cannot make a raster image: ") +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  return surface;
}

// A document of width x height pixels at options.dpi, drawn by `draw(surface, points_per_px)`.
template <typename Draw>
std::vector<std::uint8_t> document(int width, int height, const VectorOptions& options,
                                   Draw&& draw) {
  if (!(options.dpi > 0.0) || !std::isfinite(options.dpi)) {
    throw std::invalid_argument("vector: dpi must be a positive number, got " +
                                std::to_string(options.dpi));
  }
  std::vector<std::uint8_t> bytes;
  const double points_per_px = 72.0 / options.dpi;
  const double w_pt = width * points_per_px, h_pt = height * points_per_px;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      options.format == VectorFormat::Svg
          ? cairo_svg_surface_create_for_stream(appendBytes, &bytes, w_pt, h_pt)
          : cairo_pdf_surface_create_for_stream(appendBytes, &bytes, w_pt, h_pt));
  if (options.format == VectorFormat::Svg) {
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PT);
  } else {
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "kinviz");
  }
  draw(surface.get(), points_per_px);
  cairo_surface_finish(surface.get());
  const cairo_status_t status = cairo_surface_status(surface.get());
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("vector: cairo fails writing the ") +
                             vectorFormatName(options.format) + ": " +
                             cairo_status_to_string(status));
  }
  return bytes;
}

}  // namespace

std::vector<std::uint8_t> renderVector(const DrawList& unfinished_or_finished,
                                       const VectorOptions& options) {
  std::optional<DrawList> finished_copy;
  const DrawList& list = finishedList(unfinished_or_finished, finished_copy);
  const CropRect crop = options.crop.value_or(CropRect{0, 0, list.width, list.height});
  checkCrop(crop);
  return document(crop.width, crop.height, options, [&](cairo_surface_t* surface, double units) {
    drawPicture(surface, list, units, false, crop);
  });
}

std::vector<std::uint8_t> renderVector(const Composition& composition,
                                       const VectorOptions& options) {
  checkComposition(composition);
  return document(composition.width, composition.height, options,
                  [&](cairo_surface_t* surface, double units) {
                    drawComposition(surface, composition, units, false);
                  });
}

Image renderRaster(const DrawList& unfinished_or_finished) {
  return renderRaster(unfinished_or_finished,
                      {0, 0, unfinished_or_finished.width, unfinished_or_finished.height});
}

Image renderRaster(const DrawList& unfinished_or_finished, const CropRect& crop) {
  std::optional<DrawList> finished_copy;
  const DrawList& list = finishedList(unfinished_or_finished, finished_copy);
  checkCrop(crop);
  const auto surface = imageSurface(crop.width, crop.height);
  drawPicture(surface.get(), list, 1.0, true, crop);
  return imageOf(surface.get(), crop.width, crop.height);
}

Image renderRaster(const Composition& composition) {
  checkComposition(composition);
  const auto surface = imageSurface(composition.width, composition.height);
  drawComposition(surface.get(), composition, 1.0, true);
  return imageOf(surface.get(), composition.width, composition.height);
}

}  // namespace kinviz::render
