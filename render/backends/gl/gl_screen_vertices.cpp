#include "render/backends/gl/gl_screen_vertices.hpp"

#include <algorithm>
#include <cmath>

#include "render/finish/screen_geometry.hpp"

namespace kinviz::render {

namespace {

void setColor(float dst[4], const Color& c) {
  dst[0] = c.r, dst[1] = c.g, dst[2] = c.b, dst[3] = c.a;
}

}  // namespace

void ScreenVertices::clear() {
  verts.clear();
  batches.clear();
}

void ScreenVertices::truncate(std::size_t n) {
  verts.resize(n);
  while (!batches.empty() && batches.back().first >= n) batches.pop_back();
}

void ScreenVertices::addLeader(const LeaderLine& l) {
  ScreenPolyline line;
  line.half_width = l.half_width;
  line.color = l.color;
  line.length = (l.to - l.from).norm();
  line.runs.push_back({{l.from, l.to}, {0.0f, 0.0f}, {0.0f, line.length}});
  addPolyline(line);
}

ScreenVertex ScreenVertices::vertex(const Eigen::Vector2f& px, float depth, ScreenKind kind,
                                    const Color& color) const {
  ScreenVertex v{};
  v.position[0] = px.x(), v.position[1] = px.y(), v.position[2] = depth;
  v.position[3] = float(kind);
  setColor(v.color, color);
  return v;
}

// Two triangles from four corners (in order around the quad).
void ScreenVertices::quad(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c,
                          const ScreenVertex& d) {
  verts.insert(verts.end(), {a, b, c, a, c, d});
}

void ScreenVertices::addPolyline(const ScreenPolyline& line) {
  const float hw = line.half_width;
  if (!(hw > 0.0f)) return;
  if (!line.dash_pattern.empty()) {
    // A dash pattern (scene styles): each dash its own solid piece, cut on the CPU.
    ScreenPolyline solid = line;
    solid.dash_pattern.clear();
    solid.dash_px = 0.0f;
    solid.runs = dashes(line);
    addPolyline(solid);
    return;
  }
  const float total = line.length;
  const float dash = line.dash_px;
  const float hwf = hw + 1.0f;  // geometry reaches one pixel beyond the edge for the ramp
  for (const ScreenPolyline::Run& run : line.runs) {
    if (run.px.size() < 2) continue;
    const std::size_t n = run.px.size();
    std::vector<Eigen::Vector2f> normals(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Eigen::Vector2f d = (run.px[i + 1] - run.px[i]).normalized();
      normals[i] = {-d.y(), d.x()};
    }
    std::vector<ScreenVertex> left(n), right(n);
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Vector2f offset;
      float across = hwf;
      if (i == 0 || i == n - 1) {
        offset = normals[i == 0 ? 0 : n - 2] * hwf;
      } else {
        const Eigen::Vector2f sum = normals[i - 1] + normals[i];
        if (sum.norm() < 1e-3f) {
          offset = normals[i] * hwf;
        } else {
          const Eigen::Vector2f m = sum.normalized();
          float len = hwf / std::max(m.dot(normals[i]), 1e-3f);
          const float limit = 2.5f * hwf;  // miter limit: beyond it the corner is cut
          if (len > limit) {
            across = hwf * limit / len;
            len = limit;
          }
          offset = m * len;
        }
      }
      const float along = run.along[i];
      Color c = line.color;
      if (line.fade) c.a *= total > 0 ? along / total : 1.0f;
      for (int side = 0; side < 2; ++side) {
        const float sgn = side == 0 ? 1.0f : -1.0f;
        ScreenVertex v = vertex(run.px[i] + sgn * offset, run.depth[i], ScreenKind::Line, c);
        v.a[0] = sgn * across;
        v.a[1] = along;
        v.b[0] = hw;
        v.b[1] = dash;
        (side == 0 ? left : right)[i] = v;
      }
    }
    for (std::size_t i = 0; i + 1 < n; ++i) quad(left[i], left[i + 1], right[i + 1], right[i]);
  }
}

void ScreenVertices::addArrow(const ScreenArrow& arrow) {
  if (!arrow.visible) return;
  const float L = arrow.length, sw = arrow.shaft_half_width, hl = arrow.head_length,
              hw = arrow.head_half_width, outline = arrow.outline_px;
  const Eigen::Vector2f e = arrow.dir, nrm{-e.y(), e.x()};
  const float pad = outline + 1.5f;
  const float ext = std::max(hw, sw) + pad;
  ScreenVertex base = vertex({0, 0}, 0, ScreenKind::Arrow, arrow.fill);
  base.a[2] = arrow.heads > 1 ? 1.0f : 0.0f;
  base.a[3] = outline;
  base.b[0] = L, base.b[1] = sw, base.b[2] = hl, base.b[3] = hw;
  setColor(base.c, arrow.outline_color);
  const auto corner = [&](float u, float v) {
    ScreenVertex c = base;
    const Eigen::Vector2f p = arrow.tail + u * e + v * nrm;
    c.position[0] = p.x(), c.position[1] = p.y();
    c.a[0] = u, c.a[1] = v;
    return c;
  };
  quad(corner(-pad, -ext), corner(L + pad, -ext), corner(L + pad, ext), corner(-pad, ext));
}

void ScreenVertices::addMarker(const ScreenMarker& marker) {
  if (!marker.visible) return;
  const float R = marker.radius, lw = marker.line_half_width, outline = marker.outline_px;
  const float ext = 1.3f * R + lw + outline + 1.5f;
  const Eigen::Vector2f& centre = marker.centre;
  ScreenVertex base = vertex(centre, 0, ScreenKind::Marker, marker.fill);
  base.b[0] = R;
  base.b[1] = float(static_cast<int>(marker.shape));
  base.b[2] = lw;
  base.b[3] = outline;
  setColor(base.c, marker.outline_color);
  const auto corner = [&](float x, float y) {
    ScreenVertex c = base;
    c.position[0] = centre.x() + x, c.position[1] = centre.y() + y;
    c.a[0] = x, c.a[1] = y;
    return c;
  };
  quad(corner(-ext, -ext), corner(ext, -ext), corner(ext, ext), corner(-ext, ext));
}

// A finished label: its halo pass, then its glyphs, at the pen positions the finishing pass
// gave them.
void ScreenVertices::addLabel(const FinishedLabel& label, GlGlyphAtlas& atlas,
                              const FontSet& fonts) {
  const float halo = label.halo_px;
  for (int pass = halo > 0.0f ? 0 : 1; pass < 2; ++pass) {
    const Color& color = pass == 0 ? label.halo_color : label.color;
    for (const FinishedGlyph& pg : label.glyphs) {
      const AtlasGlyph& ag = atlas.glyph(fonts, pg.style, pg.glyph);
      if (ag.width <= 0) continue;
      const float k = pg.size_px / GlGlyphAtlas::kGlyphPx;
      const float x0 = pg.x + ag.x_offset * k;
      const float y0 = pg.y + ag.y_offset * k;
      const float x1 = x0 + ag.width * k, y1 = y0 + ag.height * k;
      ScreenVertex base = vertex({0, 0}, 0, ScreenKind::Glyph, color);
      base.b[0] = k;
      base.b[1] = pass == 0 ? halo : 0.0f;
      base.b[2] = 128.0f / float(GlGlyphAtlas::kPadding);
      const auto corner = [&](float x, float y, float u, float v) {
        ScreenVertex c = base;
        c.position[0] = x, c.position[1] = y;
        c.a[0] = u, c.a[1] = v;
        return c;
      };
      quad(corner(x0, y0, ag.u0, ag.v0), corner(x1, y0, ag.u1, ag.v0), corner(x1, y1, ag.u1, ag.v1),
           corner(x0, y1, ag.u0, ag.v1));
    }
  }
}

// Records that the vertices added since the last batch are of `kind`.
void ScreenVertices::closeBatch(ScreenKind kind) {
  const std::size_t first = batches.empty() ? 0 : batches.back().first + batches.back().count;
  if (verts.size() > first) batches.push_back({kind, first, verts.size() - first});
}

}  // namespace kinviz::render
