#include "render/compose/composition.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/finish/picture.hpp"
#include "render/text/label_markup.hpp"
#include "render/text/text_layout.hpp"

namespace kinviz::render {

namespace {

constexpr float kTitleBandPerSize = 1.9f;    // title band height / title size
constexpr float kCaptionBandPerSize = 1.9f;  // caption band height / caption size
constexpr float kArrowClearPx = 8.0f;        // between an arrow's ends and the panels
constexpr float kMinArrowGapPx = 56.0f;

}  // namespace

GridLayout panelGrid(const GridRequest& r) {
  if (r.count < 1) throw std::invalid_argument("composition: a grid needs at least one panel");
  const float s = r.scale;
  GridLayout g;
  g.columns = r.columns > 0 ? std::min(r.columns, r.count) : r.count;
  g.rows = (r.count + g.columns - 1) / g.columns;
  const float margin = kGridMarginPx * s;
  const float title_h = r.title ? kTitlePx * kTitleBandPerSize * s : 0.0f;
  const float caption_h = r.captions ? kCaptionPx * kCaptionBandPerSize * s : 0.0f;
  const float gap = std::max(kGridPlainGapPx * s, r.gap_px);
  const float lead = r.lead_gap ? gap : 0.0f;
  const float row_gap = kGridPlainGapPx * s;
  const float room_w = float(r.width) - 2 * margin - lead - float(g.columns - 1) * gap;
  const float room_h = float(r.height) - 2 * margin - title_h - float(g.rows) * caption_h -
                       float(g.rows - 1) * row_gap;
  const int pw = int(std::floor(room_w / float(g.columns)));
  const int ph = int(std::floor(room_h / float(g.rows)));
  if (pw < 16 || ph < 16)
    throw std::invalid_argument(
        "composition: " + std::to_string(r.count) + " panels in " + std::to_string(g.rows) +
        " row(s) of " + std::to_string(g.columns) + " do not fit into " + std::to_string(r.width) +
        "x" + std::to_string(r.height) + " pixels, expected a larger size or fewer panels per row");
  // What the rounding leaves is split evenly on both sides.
  const float x0 = margin + lead + 0.5f * (room_w - float(g.columns * pw));
  const float y0 = margin + title_h + 0.5f * (room_h - float(g.rows * ph));
  g.title_baseline = margin + 1.05f * kTitlePx * s;
  for (int k = 0; k < r.count; ++k) {
    const int row = k / g.columns, col = k % g.columns;
    PanelRect rect;
    rect.x = int(std::lround(x0 + float(col) * (float(pw) + gap)));
    rect.y = int(std::lround(y0 + float(row) * (float(ph) + caption_h + row_gap)));
    rect.w = pw;
    rect.h = ph;
    g.panels.push_back(rect);
    g.captions.push_back({float(rect.x) + 0.5f * float(pw),
                          float(rect.y + ph) + 0.62f * kCaptionPx * kCaptionBandPerSize * s});
  }
  return g;
}

std::pair<int, int> gridSize(const GridRequest& r, int panel_w, int panel_h) {
  const float s = r.scale;
  const int columns = r.columns > 0 ? std::min(r.columns, r.count) : r.count;
  const int rows = (r.count + columns - 1) / columns;
  const float margin = kGridMarginPx * s;
  const float title_h = r.title ? kTitlePx * kTitleBandPerSize * s : 0.0f;
  const float caption_h = r.captions ? kCaptionPx * kCaptionBandPerSize * s : 0.0f;
  const float gap = std::max(kGridPlainGapPx * s, r.gap_px);
  const float lead = r.lead_gap ? gap : 0.0f;
  const float w = 2 * margin + lead + float(columns * panel_w) + float(columns - 1) * gap;
  const float h = 2 * margin + title_h + float(rows) * (float(panel_h) + caption_h) +
                  float(rows - 1) * kGridPlainGapPx * s;
  return {int(std::ceil(w)), int(std::ceil(h))};
}

float arrowGapPx(const std::vector<std::string>& labels, float scale) {
  float widest = 0;
  for (const std::string& l : labels) {
    if (l.empty()) continue;
    const TextLayout t =
        layoutText(parseLabel(l), kArrowLabelPx * scale, Align::Center, defaultFonts());
    widest = std::max(widest, t.width);
  }
  return std::max(kMinArrowGapPx * scale, widest + 2 * (kArrowClearPx + 6.0f) * scale);
}

DrawList overlayList(int width, int height, float scale) {
  DrawList list;
  list.width = width;
  list.height = height;
  list.scale = scale;
  list.transparent = true;
  list.background = {0, 0, 0, 0};
  list.camera.projection = Projection::Orthographic;
  list.camera.target = {0.5f * float(width), 0.5f * float(height), 0.0f};
  list.camera.eye = list.camera.target + Eigen::Vector3f(0, 0, 10);
  list.camera.up = {0, 1, 0};
  list.camera.half_height = 0.5f * float(height);
  list.camera.near_plane = 0.1f;
  list.camera.far_plane = 100.0f;
  return list;
}

Eigen::Vector3f CompositionOverlay::world(Eigen::Vector2f px) const {
  return {px.x(), float(list_.height) - px.y(), 0.0f};
}

void CompositionOverlay::text(const std::string& markup, Eigen::Vector2f at, float size_px,
                              Align align, const Color& color, bool bold) {
  text(parseLabel(markup), at, size_px, align, color, bold);
}

void CompositionOverlay::text(std::vector<TextSpan> spans, Eigen::Vector2f at, float size_px,
                              Align align, const Color& color, bool bold) {
  Text t;
  t.spans = std::move(spans);
  if (bold)
    for (TextSpan& span : t.spans) span.bold = true;
  t.anchor = {at.x(), at.y(), 0.0f};
  t.screen_space = true;
  t.size_px = size_px;
  t.color = color;
  t.halo = false;
  t.align = align;
  list_.texts.push_back(std::move(t));
}

void CompositionOverlay::arrow(Eigen::Vector2f from, Eigen::Vector2f to, const Color& color,
                               float width_px, float head_px) {
  Arrow a;
  a.tail = world(from);
  a.head = world(to);
  a.color = color;
  a.width_px = width_px;
  a.head_px = head_px;
  list_.arrows.push_back(a);
}

void CompositionOverlay::line(const std::vector<Eigen::Vector2f>& points, const Color& color,
                              float width_px, bool dashed) {
  Polyline p;
  for (const Eigen::Vector2f& q : points) p.points.push_back(world(q));
  p.color = color;
  p.width_px = width_px;
  p.dashed = dashed;
  p.on_top = true;
  list_.polylines.push_back(std::move(p));
}

void CompositionOverlay::dot(Eigen::Vector2f at, const Color& color, float size_px) {
  Marker m;
  m.position = world(at);
  m.color = color;
  m.shape = MarkerShape::Dot;
  m.size_px = size_px;
  list_.markers.push_back(m);
}

void arrowBetween(const PanelRect& from, const PanelRect& to, float gap_px, float scale,
                  Eigen::Vector2f& tail, Eigen::Vector2f& head, Eigen::Vector2f& label_at) {
  const float clear = kArrowClearPx * scale;
  const float y = float(to.y) + 0.5f * float(to.h);
  head = {float(to.x) - clear, y};
  if (from.y == to.y && from.x < to.x) {
    tail = {float(from.x + from.w) + clear, y};
  } else {
    tail = {float(to.x) - gap_px + clear, y};
  }
  label_at = {0.5f * (tail.x() + head.x()), y - 10.0f * scale};
}

void finishComposition(Composition& c) {
  for (CompositionPanel& p : c.panels)
    if (!p.list.finished.done) finishPicture(p.list);
  if (!c.overlay.finished.done) finishPicture(c.overlay);
}

}  // namespace kinviz::render
