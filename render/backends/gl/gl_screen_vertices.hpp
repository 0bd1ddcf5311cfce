#pragma once
// The vertices the GL renderer draws the screen-space items of a finished picture with: lines
// (polylines, leader lines), arrows, markers and glyphs, each a quad (or a strip of quads)
// whose fragment shader (render/backends/gl/shaders/screen_fragment.glsl, one program per kind)
// anti-aliases the shape from a signed distance. Only geometry the finishing pass decided: no
// layout here.

#include <cstddef>
#include <vector>

#include "render/backends/gl/gl_glyph_atlas.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/text/font.hpp"

namespace kinviz::render {

/// The screen-space shader kinds (KIND in the fragment shader): llvmpipe runs every branch of
/// an uber-shader, so each kind has its own program.
enum class ScreenKind : int { Line = 0, Arrow = 1, Marker = 2, Glyph = 3 };
inline constexpr int kScreenKinds = 4;

/// One vertex of the screen-space items (20 floats): pixel position, NDC depth and kind; the
/// colour; three attributes whose meaning depends on the kind (see the fragment shader).
struct ScreenVertex {
  float position[4];
  float color[4];
  float a[4];
  float b[4];
  float c[4];
};

/// Consecutive vertices of one kind, in drawing order.
struct ScreenBatch {
  ScreenKind kind;
  std::size_t first, count;
};

/// A frame's screen-space vertices and their batches.
class ScreenVertices {
 public:
  void clear();
  /// Drops the vertices from index n on (and their batches).
  void truncate(std::size_t n);
  void addPolyline(const ScreenPolyline& line);
  void addArrow(const ScreenArrow& arrow);
  void addMarker(const ScreenMarker& marker);
  void addLeader(const LeaderLine& leader);
  /// A label's halo pass, then its glyphs, at the pen positions the finishing pass gave them;
  /// throws AtlasFull.
  void addLabel(const FinishedLabel& label, GlGlyphAtlas& atlas, const FontSet& fonts);
  /// Records that the vertices added since the last batch are of `kind`.
  void closeBatch(ScreenKind kind);

  std::vector<ScreenVertex> verts;
  std::vector<ScreenBatch> batches;

 private:
  ScreenVertex vertex(const Eigen::Vector2f& px, float depth, ScreenKind kind,
                      const Color& color) const;
  void quad(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c,
            const ScreenVertex& d);
};

}  // namespace kinviz::render
