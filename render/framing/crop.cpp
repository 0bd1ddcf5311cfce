#include "render/framing/crop.hpp"

#include <algorithm>
#include <cmath>

#include "render/framing/framing_items.hpp"

namespace kinviz::render {

namespace {

struct Extent {
  float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  void add(const Eigen::Vector2f& p, float r) {
    if (!p.allFinite()) return;
    x0 = std::min(x0, p.x() - r), y0 = std::min(y0, p.y() - r);
    x1 = std::max(x1, p.x() + r), y1 = std::max(y1, p.y() + r);
  }
};

}  // namespace

std::optional<Box2> contentBox(const DrawList& list) {
  const FinishedPicture& f = list.finished;
  const float scale = list.scale;
  Extent e;
  for (std::size_t k = 0; k < f.solids.size() && k < list.meshes.size(); ++k) {
    if (f.solids[k].hull.empty()) continue;  // not drawn
    for (const Eigen::Vector3f& q : silhouettePoints(list.meshes[k], list.camera)) {
      const Eigen::Vector3f p = list.camera.project(q, list.width, list.height);
      e.add(p.head<2>(), 1.5f * scale);  // with the outline
    }
  }
  for (std::size_t k = 0; k < f.polylines.size(); ++k) {
    if (k < list.polylines.size() && list.polylines[k].backdrop) continue;
    for (const ScreenPolyline::Run& run : f.polylines[k].runs)
      for (const Eigen::Vector2f& p : run.px) e.add(p, f.polylines[k].half_width);
  }
  for (const ScreenArrow& a : f.arrows) {
    if (!a.visible) continue;
    for (const Eigen::Vector2f& p : a.outline) e.add(p, a.outline_px);
  }
  for (const ScreenMarker& m : f.markers) {
    if (!m.visible) continue;
    float r = m.radius + m.outline_px;
    if (m.shape == MarkerShape::Icr) r = std::max(r, 1.3f * m.radius + m.line_half_width);
    if (m.shape == MarkerShape::Cross) r = 0.7072f * m.radius + m.line_half_width;
    e.add(m.centre, r);
  }
  for (const LeaderLine& l : f.leaders) {
    e.add(l.from, l.half_width);
    e.add(l.to, l.half_width);
  }
  for (const FinishedLabel& l : f.labels) {
    e.add({l.ink.x0, l.ink.y0}, l.halo_px);
    e.add({l.ink.x1, l.ink.y1}, l.halo_px);
  }
  const Box2 box{std::max(e.x0, 0.0f), std::max(e.y0, 0.0f), std::min(e.x1, float(list.width)),
                 std::min(e.y1, float(list.height))};
  if (!(box.x0 < box.x1) || !(box.y0 < box.y1)) return std::nullopt;
  return box;
}

CropRect cropRect(const Box2& content, float margin_px) {
  const float m = std::max(margin_px, 0.0f);
  CropRect r;
  r.x = int(std::floor(content.x0 - m));
  r.y = int(std::floor(content.y0 - m));
  r.width = std::max(1, int(std::ceil(content.x1 + m)) - r.x);
  r.height = std::max(1, int(std::ceil(content.y1 + m)) - r.y);
  return r;
}

CropRect cropRectOf(const DrawList& list, float margin_px) {
  const std::optional<Box2> box = contentBox(list);
  if (!box) return {0, 0, list.width, list.height};
  return cropRect(*box, margin_px);
}

Image cropImage(const Image& image, const CropRect& rect, const Color& background,
                bool transparent) {
  Image out(rect.width, rect.height);
  std::uint8_t bg[4] = {0, 0, 0, 0};
  if (!transparent) {
    const float c[4] = {background.r, background.g, background.b, background.a};
    for (int k = 0; k < 4; ++k)
      bg[k] = std::uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
  }
  for (int y = 0; y < rect.height; ++y) {
    const int sy = rect.y + y;
    for (int x = 0; x < rect.width; ++x) {
      const int sx = rect.x + x;
      const bool inside = sx >= 0 && sy >= 0 && sx < image.width && sy < image.height;
      std::copy_n(inside ? image.pixel(sx, sy) : bg, 4, out.pixel(x, y));
    }
  }
  return out;
}

}  // namespace kinviz::render
