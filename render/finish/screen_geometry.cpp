#include "render/finish/screen_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "render/finish/convex_polygon.hpp"
#include "render/finish/msaa_regions.hpp"
#include "render/solids/unit_meshes.hpp"

namespace kinviz::render {

Projector::Projector(const DrawList& list)
    : Projector(list.camera, list.width, list.height, list.scale) {}

Projector::Projector(const Camera& camera, int width, int height, float scale)
    : camera_(camera),
      view_proj_(camera.projectionMatrix(float(width) / float(std::max(height, 1))) *
                 camera.view()),
      width_(width),
      height_(height),
      scale_(scale) {}

ScreenPoint Projector::project(const Eigen::Vector3f& world) const {
  const Eigen::Vector4f clip = view_proj_ * world.homogeneous();
  ScreenPoint p;
  if (!(clip.w() > 1e-6f) || !clip.allFinite()) return p;
  const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
  p.px = {(ndc.x() * 0.5f + 0.5f) * float(width_), (0.5f - ndc.y() * 0.5f) * float(height_)};
  p.depth = ndc.z();
  p.valid = std::abs(p.px.x()) < 1e7f && std::abs(p.px.y()) < 1e7f;
  return p;
}

Color darker(const Color& c, float f) {
  return {c.r * f, c.g * f, c.b * f, c.a};
}

ScreenArrow screenArrow(const Arrow& arrow, const Projector& p) {
  ScreenArrow s;
  s.fill = arrow.color;
  s.outline_color = darker(arrow.color, 0.35f);
  if (!((arrow.head - arrow.tail).norm() > 0.0f)) return s;  // zero length (or NaN)
  const ScreenPoint t = p.project(arrow.tail), h = p.project(arrow.head);
  if (!t.valid || !h.valid) return s;
  const Eigen::Vector2f delta = h.px - t.px;
  const float L = delta.norm();
  if (!(L > 0.5f)) return s;  // pointing at the eye: nothing visible to draw
  const float scale = p.scale();
  s.visible = true;
  s.tail = t.px;
  s.tip = h.px;
  s.dir = delta / L;
  s.length = L;
  s.shaft_half_width = std::max(0.5f * arrow.width_px * scale, 0.5f);
  s.heads = arrow.double_head ? 2 : 1;
  const float max_heads = arrow.double_head ? 1.62f : 1.0f;
  // Short arrows keep a proportionate head.
  s.head_length = std::min(std::max(arrow.head_px * scale, 1.0f), 0.7f * L / max_heads);
  s.head_half_width = std::max(0.42f * s.head_length, s.shaft_half_width + 0.75f * scale);
  const float last_tip = arrow.double_head ? L - 0.62f * s.head_length : L;
  s.shaft_end = std::max(last_tip - 0.6f * s.head_length, 0.0f);
  s.outline_px = 1.0f * scale;
  // The union as one polygon, counter-clockwise in (u, v): the shaft meets the rearmost head's
  // base; a second head's base corners stand out of the first one's sides.
  const float hl = s.head_length, hw = s.head_half_width, sw = s.shaft_half_width;
  const Eigen::Vector2f n{-s.dir.y(), s.dir.x()};
  const auto at = [&](float u, float v) { return Eigen::Vector2f(s.tail + u * s.dir + v * n); };
  std::vector<std::pair<float, float>> half;  // the +v side from the tail to the tip
  const float rear_base = last_tip - hl;
  half.push_back({0.0f, sw});
  half.push_back({rear_base, sw});
  half.push_back({rear_base, hw});
  if (arrow.double_head) half.push_back({L - hl, hw * (1.0f - (L - hl - rear_base) / hl)});
  if (arrow.double_head) half.push_back({L - hl, hw});
  for (const auto& [u, v] : half) s.outline.push_back(at(u, -v));
  s.outline.push_back(at(L, 0.0f));
  for (auto it = half.rbegin(); it != half.rend(); ++it)
    s.outline.push_back(at(it->first, it->second));
  return s;
}

ScreenPolyline screenPolyline(const Polyline& line, const Projector& p) {
  ScreenPolyline s;
  const float scale = p.scale();
  s.half_width = 0.5f * line.width_px * scale;
  s.dash_px = line.dashed ? std::max(line.dash_px * scale, 1.0f) : 0.0f;
  for (const float d : line.dash_pattern_px) s.dash_pattern.push_back(std::max(d * scale, 0.5f));
  if (s.dash_pattern.size() % 2 != 0) s.dash_pattern.clear();
  s.fade = line.fade;
  s.on_top = line.on_top;
  s.color = line.color;
  if (!(s.half_width > 0.0f)) return s;
  // Project and split where points fall behind the eye; drop repeated screen points.
  s.runs.emplace_back();
  Eigen::Vector2f last{0, 0};
  bool have_last = false;
  for (const Eigen::Vector3f& w : line.points) {
    const ScreenPoint q = p.project(w);
    if (!q.valid) {
      if (!s.runs.back().px.empty()) s.runs.emplace_back();
      continue;
    }
    ScreenPolyline::Run& run = s.runs.back();
    if (!run.px.empty() && (run.px.back() - q.px).norm() < 1e-3f) continue;
    // Along continues over the gap behind the eye as it did in the raster renderer: only the
    // drawn pieces count.
    if (!run.px.empty()) s.length += (q.px - run.px.back()).norm();
    run.px.push_back(q.px);
    run.depth.push_back(q.depth);
    run.along.push_back(s.length);
    last = q.px;
    have_last = true;
  }
  (void)last;
  (void)have_last;
  std::erase_if(s.runs, [](const ScreenPolyline::Run& r) { return r.px.size() < 2; });
  return s;
}

std::vector<ScreenPolyline::Run> dashes(const ScreenPolyline& line) {
  const bool patterned = !line.dash_pattern.empty();
  if (!patterned && !(line.dash_px > 0.0f)) return line.runs;
  // The pattern's boundaries within one period: on pieces from bounds[2k] to bounds[2k + 1].
  std::vector<float> bounds{0.0f};
  if (patterned) {
    for (const float p : line.dash_pattern) bounds.push_back(bounds.back() + p);
  } else {
    bounds = {0.0f, line.dash_px, 2.0f * line.dash_px};
  }
  const float period = bounds.back();
  // Position within the period, and the next boundary after `a` (absolute).
  const auto phase = [&](float a) { return a - std::floor(a / period) * period; };
  const auto nextBoundary = [&](float a) {
    const float base = a - phase(a), ph = phase(a);
    for (const float b : bounds)
      if (b > ph) return base + b;
    return base + period;
  };
  const auto on = [&](float a) {
    const float ph = phase(a);
    for (std::size_t k = 0; k + 1 < bounds.size(); k += 2)
      if (ph >= bounds[k] && ph < bounds[k + 1]) return true;
    return false;
  };
  std::vector<ScreenPolyline::Run> out;
  for (const ScreenPolyline::Run& run : line.runs) {
    ScreenPolyline::Run cur;
    const auto emit = [&] {
      if (cur.px.size() >= 2) out.push_back(cur);
      cur = {};
    };
    const auto add = [&](std::size_t i, float a) {
      const float a0 = run.along[i], a1 = run.along[i + 1];
      const float u = a1 > a0 ? (a - a0) / (a1 - a0) : 0.0f;
      cur.px.push_back(run.px[i] + u * (run.px[i + 1] - run.px[i]));
      cur.depth.push_back(run.depth[i] + u * (run.depth[i + 1] - run.depth[i]));
      cur.along.push_back(a);
    };
    for (std::size_t i = 0; i + 1 < run.px.size(); ++i) {
      float a = run.along[i];
      const float end = run.along[i + 1];
      while (a < end) {
        // The next dash boundary after a.
        const float next = std::min(end, std::max(nextBoundary(a), a + 1e-4f));
        if (on(a + 0.5f * (next - a))) {
          if (cur.px.empty()) add(i, a);
          add(i, next);
        } else {
          emit();
        }
        a = next;
      }
    }
    emit();
  }
  return out;
}

ScreenMarker screenMarker(const Marker& marker, const Projector& p) {
  ScreenMarker s;
  s.shape = marker.shape;
  s.fill = marker.color;
  s.outline_color = darker(marker.color, 0.35f);
  const ScreenPoint q = p.project(marker.position);
  const float scale = p.scale();
  s.radius = 0.5f * marker.size_px * scale;
  if (!q.valid || !(s.radius > 0.0f)) return s;
  s.visible = true;
  s.centre = q.px;
  s.depth = q.depth;
  s.line_half_width = std::max(0.75f * scale, 0.12f * s.radius);
  s.outline_px = marker.shape == MarkerShape::Dot ? 1.0f * scale : 0.0f;
  return s;
}

ScreenSolid screenSolid(const Mesh& mesh, const Projector& p) {
  ScreenSolid s;
  if (!isDrawable(mesh)) return s;
  const auto [lo, hi] = localBounds(mesh);
  std::vector<Eigen::Vector2f> corners;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3f local{(c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                                (c & 4) ? hi.z() : lo.z()};
    const ScreenPoint q = p.project(mesh.pose * local);
    if (!q.valid) return s;
    corners.push_back(q.px);
  }
  s.hull = convexHull(std::move(corners));
  return s;
}

int solidDetail(const Mesh& mesh, const Projector& p) {
  if (mesh.shape == Shape::Triangles) return 0;  // drawn as loaded
  const Camera& cam = p.camera();
  const float radius = mesh.size.x() * mesh.pose.linear().colwise().norm().maxCoeff();
  Eigen::Vector3f nearest = mesh.pose.translation();
  if (mesh.shape != Shape::Sphere && mesh.shape != Shape::Box) {
    const float lo = mesh.shape == Shape::Cone ? 0.0f : -0.5f * mesh.size.z();
    const float hi = mesh.shape == Shape::Cone ? mesh.size.z() : 0.5f * mesh.size.z();
    const Eigen::Vector3f a = mesh.pose * Eigen::Vector3f(0, 0, lo);
    const Eigen::Vector3f b = mesh.pose * Eigen::Vector3f(0, 0, hi);
    nearest = (a - cam.eye).squaredNorm() < (b - cam.eye).squaredNorm() ? a : b;
  }
  const Eigen::Vector3f towards_eye = (cam.eye - nearest).normalized();
  const float world_per_px = cam.worldPerPixel(nearest + radius * towards_eye, p.height());
  return roundDetail(radius * p.scale() / world_per_px);
}

std::vector<SolidPart> solidParts(const Mesh& mesh, float grow) {
  const Eigen::Matrix4f pose = mesh.pose.matrix();
  const auto scaled = [&](float sx, float sy, float sz, float dz) {
    Eigen::Matrix4f s = Eigen::Matrix4f::Identity();
    s(0, 0) = sx, s(1, 1) = sy, s(2, 2) = sz, s(2, 3) = dz;
    return Eigen::Matrix4f(pose * s);
  };
  const Eigen::Vector3f& z = mesh.size;
  const float r = z.x() + grow;
  using U = SolidPart::Unit;
  switch (mesh.shape) {
    case Shape::Box:
      return {{U::Box, scaled(z.x() + 2 * grow, z.y() + 2 * grow, z.z() + 2 * grow, 0)}};
    case Shape::Cylinder:
      return {{U::Cylinder, scaled(r, r, z.z() + 2 * grow, 0)}};
    case Shape::Sphere:
      return {{U::Sphere, scaled(r, r, r, 0)}};
    case Shape::Capsule:
      return {{U::Cylinder, scaled(r, r, z.z(), 0)},
              {U::Sphere, scaled(r, r, r, 0.5f * z.z())},
              {U::Sphere, scaled(r, r, r, -0.5f * z.z())}};
    case Shape::Cone:
      return {{U::Cone, scaled(r, r, z.z() + 2 * grow, -grow)}};
    case Shape::Triangles:
      return {};  // no unit mesh: its own triangles (gl_solid_pass, solid_polygons)
  }
  return {};
}

float distanceToSegment(const Eigen::Vector2f& q, const Eigen::Vector2f& a,
                        const Eigen::Vector2f& b) {
  const Eigen::Vector2f ab = b - a;
  const float len2 = ab.squaredNorm();
  const float h = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
  return (q - (a + h * ab)).norm();
}

namespace {

Eigen::Vector2f clampToBox(const Eigen::Vector2f& q, const Box2& b) {
  return {std::clamp(q.x(), b.x0, b.x1), std::clamp(q.y(), b.y0, b.y1)};
}

// Distance from the box to segment ab, and the segment's point nearest the box.
float boxToSegment(const Box2& box, const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                   Eigen::Vector2f* nearest) {
  // Sample-free: the minimum is at a segment end, at a box corner's projection, or zero where
  // the segment crosses the box; a fine subdivision of the segment finds it within 1/64.
  float best = std::numeric_limits<float>::infinity();
  Eigen::Vector2f best_point = a;
  const auto consider = [&](const Eigen::Vector2f& s) {
    const float d = (s - clampToBox(s, box)).norm();
    if (d < best) best = d, best_point = s;
  };
  consider(a);
  consider(b);
  const Eigen::Vector2f ab = b - a;
  const float len2 = ab.squaredNorm();
  if (len2 > 0) {
    const Eigen::Vector2f corners[4] = {
        {box.x0, box.y0}, {box.x1, box.y0}, {box.x1, box.y1}, {box.x0, box.y1}};
    for (const auto& c : corners) consider(a + std::clamp((c - a).dot(ab) / len2, 0.0f, 1.0f) * ab);
    // Crossing the box: distance 0 somewhere on the segment.
    const int n = 64;
    for (int i = 1; i < n && best > 0; ++i) consider(a + (float(i) / n) * ab);
  }
  if (nearest) *nearest = best_point;
  return best;
}

}  // namespace

float distanceToItem(const Box2& box, const FinishedPicture& picture, ItemRef ref,
                     Eigen::Vector2f* nearest) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const auto valid = [&](std::size_t n) { return ref.index >= 0 && std::size_t(ref.index) < n; };
  switch (ref.kind) {
    case ItemKind::None:
      return kInf;
    case ItemKind::Arrow: {
      if (!valid(picture.arrows.size())) return kInf;
      const ScreenArrow& a = picture.arrows[std::size_t(ref.index)];
      if (!a.visible) return kInf;
      const float d = boxToSegment(box, a.tail, a.tip, nearest);
      return std::max(0.0f, d - a.shaft_half_width);
    }
    case ItemKind::Marker: {
      if (!valid(picture.markers.size())) return kInf;
      const ScreenMarker& m = picture.markers[std::size_t(ref.index)];
      if (!m.visible) return kInf;
      if (nearest) *nearest = m.centre;
      return std::max(0.0f, (m.centre - clampToBox(m.centre, box)).norm() - m.radius);
    }
    case ItemKind::Mesh: {
      if (!valid(picture.solids.size())) return kInf;
      const auto& hull = picture.solids[std::size_t(ref.index)].hull;
      if (hull.empty()) return kInf;
      float best = kInf;
      for (std::size_t i = 0; i < hull.size(); ++i) {
        Eigen::Vector2f q;
        const float d = boxToSegment(box, hull[i], hull[(i + 1) % hull.size()], &q);
        if (d < best) {
          best = d;
          if (nearest) *nearest = q;
        }
      }
      if (coveredArea(box, hull) > 0.0f) best = 0.0f;
      return best;
    }
    case ItemKind::Polyline: {
      if (!valid(picture.polylines.size())) return kInf;
      float best = kInf;
      for (const auto& run : picture.polylines[std::size_t(ref.index)].runs) {
        for (std::size_t i = 0; i + 1 < run.px.size(); ++i) {
          Eigen::Vector2f q;
          const float d = boxToSegment(box, run.px[i], run.px[i + 1], &q);
          if (d < best) {
            best = d;
            if (nearest) *nearest = q;
          }
        }
      }
      return best;
    }
  }
  return kInf;
}

}  // namespace kinviz::render
