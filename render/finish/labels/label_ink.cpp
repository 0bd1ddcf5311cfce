#include "render/finish/labels/label_ink.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/finish/convex_polygon.hpp"
#include "render/framing/framing_items.hpp"

namespace kinviz::render {

namespace {

// An anti-aliased edge reaches this far beyond a shape (pixels at scale 1).
constexpr float kAntialiasPx = 0.5f;
// A fading trace is this faint over the first part of its length (alpha below a fifth of its
// colour's): not ink a label must avoid.
constexpr float kFaintAlong = 0.2f;
// A solid's drawn outline, half width (pixels at scale 1).
constexpr float kSolidEdgePx = 1.0f;

// A piece: the polygon within `grow` of the core, or the core itself.
void add(std::vector<InkPiece>& out, std::vector<Eigen::Vector2f> polygon, ItemRef item,
         std::vector<Eigen::Vector2f> core, float grow, bool soft = false) {
  if (polygon.size() < 3) return;
  InkPiece piece;
  piece.bounds = boundsOf(polygon);
  piece.polygon = std::move(polygon);
  piece.item = item;
  piece.soft = soft;
  piece.core = std::move(core);
  piece.grow = grow;
  out.push_back(std::move(piece));
}

void addSegment(std::vector<InkPiece>& out, const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                float half_width, ItemRef item) {
  add(out, thickSegment(a, b, half_width), item, {a, b}, half_width);
}

void addDisc(std::vector<InkPiece>& out, const Eigen::Vector2f& c, float radius, ItemRef item) {
  add(out, discPolygon(c, radius), item, {c}, radius);
}

void addGrown(std::vector<InkPiece>& out, std::vector<Eigen::Vector2f> polygon, float grow,
              ItemRef item) {
  std::vector<Eigen::Vector2f> grown = grownPolygon(polygon, grow);
  add(out, std::move(grown), item, std::move(polygon), grow);
}

void arrowInk(std::vector<InkPiece>& out, const ScreenArrow& a, ItemRef item, float scale) {
  if (!a.visible) return;
  const float ring = a.outline_px + kAntialiasPx * scale;
  const Eigen::Vector2f n{-a.dir.y(), a.dir.x()};
  const auto at = [&](float u, float v) { return Eigen::Vector2f(a.tail + u * a.dir + v * n); };
  const float hl = a.head_length, hw = a.head_half_width;
  const float last_tip = a.heads == 2 ? a.length - 0.62f * hl : a.length;
  const float rear_base = std::max(last_tip - hl, 0.0f);
  // The shaft up to the rearmost head's base (into it a little, where they join).
  addSegment(out, a.tail, at(rear_base, 0.0f), a.shaft_half_width + ring, item);
  const auto head = [&](float tip) {
    addGrown(out, {at(tip - hl, -hw), at(tip, 0.0f), at(tip - hl, hw)}, ring, item);
  };
  head(a.length);
  if (a.heads == 2) head(last_tip);
}

void polylineInk(std::vector<InkPiece>& out, const ScreenPolyline& l, ItemRef item, float scale) {
  const float hw = l.half_width + kAntialiasPx * scale;
  for (const ScreenPolyline::Run& run : l.runs)
    for (std::size_t i = 1; i < run.px.size(); ++i) {
      if (l.fade && l.length > 0 && run.along[i] < kFaintAlong * l.length) continue;
      addSegment(out, run.px[i - 1], run.px[i], hw, item);
    }
}

void markerInk(std::vector<InkPiece>& out, const ScreenMarker& m, ItemRef item, float scale) {
  if (!m.visible) return;
  const float aa = kAntialiasPx * scale;
  const float r = m.radius, w = m.line_half_width + aa;
  switch (m.shape) {
    case MarkerShape::Dot:
      addDisc(out, m.centre, r + m.outline_px + aa, item);
      break;
    case MarkerShape::Cross: {
      const float e = 0.7071f * r;
      addSegment(out, m.centre - Eigen::Vector2f(e, e), m.centre + Eigen::Vector2f(e, e), w, item);
      addSegment(out, m.centre - Eigen::Vector2f(e, -e), m.centre + Eigen::Vector2f(e, -e), w,
                 item);
      break;
    }
    case MarkerShape::Icr: {
      const float e = 1.3f * r;
      addDisc(out, m.centre, r + aa, item);
      addSegment(out, m.centre - Eigen::Vector2f(e, 0), m.centre + Eigen::Vector2f(e, 0), w, item);
      addSegment(out, m.centre - Eigen::Vector2f(0, e), m.centre + Eigen::Vector2f(0, e), w, item);
      break;
    }
    case MarkerShape::Circle:
    case MarkerShape::CentreOfMass:
      addDisc(out, m.centre, r + aa, item);
      break;
  }
}

}  // namespace

std::vector<InkPiece> pictureInk(const DrawList& list, const Projector& p) {
  const FinishedPicture& f = list.finished;
  const float scale = list.scale;
  std::vector<InkPiece> out;
  for (std::size_t k = 0; k < f.arrows.size(); ++k)
    arrowInk(out, f.arrows[k], {ItemKind::Arrow, int(k)}, scale);
  // The ground grid's axes are its wider lines.
  float thinnest_backdrop = std::numeric_limits<float>::infinity();
  for (const Polyline& l : list.polylines)
    if (l.backdrop) thinnest_backdrop = std::min(thinnest_backdrop, l.width_px);
  for (std::size_t k = 0; k < f.polylines.size() && k < list.polylines.size(); ++k) {
    const Polyline& l = list.polylines[k];
    if (l.backdrop && !(l.width_px > thinnest_backdrop)) continue;
    // A grid axis as drawn before it gave way under the labels (backdrop_gaps.hpp).
    polylineInk(out, l.backdrop ? screenPolyline(l, p) : f.polylines[k],
                {ItemKind::Polyline, int(k)}, scale);
  }
  for (std::size_t k = 0; k < f.markers.size(); ++k)
    markerInk(out, f.markers[k], {ItemKind::Marker, int(k)}, scale);
  for (std::size_t k = 0; k < f.solids.size() && k < list.meshes.size(); ++k) {
    if (f.solids[k].hull.size() < 3) continue;  // not drawn
    // The outline as drawn (framing's silhouette points), tighter than the projected bounding
    // box of f.solids[k].hull: a thin bar seen at an angle leaves room beside it.
    std::vector<Eigen::Vector2f> outline;
    for (const Eigen::Vector3f& q : silhouettePoints(list.meshes[k], list.camera)) {
      const ScreenPoint s = p.project(q);
      if (s.valid) outline.push_back(s.px);
    }
    std::vector<Eigen::Vector2f> hull =
        outline.size() >= 3 ? convexHull(std::move(outline)) : f.solids[k].hull;
    if (hull.size() < 3) continue;
    const ItemRef item{ItemKind::Mesh, int(k)};
    const float edge = kSolidEdgePx * scale;
    for (std::size_t i = 0; i < hull.size(); ++i)
      addSegment(out, hull[i], hull[(i + 1) % hull.size()], edge, item);
    std::vector<Eigen::Vector2f> face = hull;
    add(out, std::move(hull), item, std::move(face), 0.0f, /*soft=*/true);
  }
  return out;
}

float boxToInk(const Box2& box, const InkPiece& piece) {
  return std::max(0.0f, boxToPolygon(box, piece.core) - piece.grow);
}

bool boxMeetsInk(const Box2& box, const InkPiece& piece) {
  const Box2& b = piece.bounds;
  if (b.x1 < box.x0 || b.x0 > box.x1 || b.y1 < box.y0 || b.y0 > box.y1) return false;
  return boxMeetsPolygon(box, piece.polygon);
}

}  // namespace kinviz::render
