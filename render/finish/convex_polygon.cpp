#include "render/finish/convex_polygon.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace kinviz::render {

namespace {

// Twice the signed area of triangle o, a, b (positive when a -> b turns counter-clockwise).
float cross(const Eigen::Vector2f& o, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

std::vector<Eigen::Vector2f> convexHull(std::vector<Eigen::Vector2f> p) {
  if (p.size() < 3) return p;
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  // Andrew's monotone chain.
  std::vector<Eigen::Vector2f> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0.0f) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(h[k - 2], h[k - 1], p[i]) <= 0.0f) --k;
    h[k++] = p[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;
}

float coveredArea(const Box2& box, const std::vector<Eigen::Vector2f>& hull) {
  if (hull.size() < 3) return 0.0f;
  // Clip the polygon by the box's four half-planes (Sutherland-Hodgman), then the shoelace.
  std::vector<Eigen::Vector2f> poly = hull, next;
  const auto clip = [&](auto inside, auto cut) {
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2f& a = poly[i];
      const Eigen::Vector2f& b = poly[(i + 1) % poly.size()];
      const bool ia = inside(a), ib = inside(b);
      if (ia) next.push_back(a);
      if (ia != ib) next.push_back(cut(a, b));
    }
    std::swap(poly, next);
  };
  const auto atX = [](float x) {
    return [x](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
      const float t = (x - a.x()) / (b.x() - a.x());
      return Eigen::Vector2f(x, a.y() + t * (b.y() - a.y()));
    };
  };
  const auto atY = [](float y) {
    return [y](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
      const float t = (y - a.y()) / (b.y() - a.y());
      return Eigen::Vector2f(a.x() + t * (b.x() - a.x()), y);
    };
  };
  clip([&](const Eigen::Vector2f& q) { return q.x() >= box.x0; }, atX(box.x0));
  if (poly.empty()) return 0.0f;
  clip([&](const Eigen::Vector2f& q) { return q.x() <= box.x1; }, atX(box.x1));
  if (poly.empty()) return 0.0f;
  clip([&](const Eigen::Vector2f& q) { return q.y() >= box.y0; }, atY(box.y0));
  if (poly.empty()) return 0.0f;
  clip([&](const Eigen::Vector2f& q) { return q.y() <= box.y1; }, atY(box.y1));
  float twice = 0.0f;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2f& a = poly[i];
    const Eigen::Vector2f& b = poly[(i + 1) % poly.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5f * std::abs(twice);
}

bool boxMeetsPolygon(const Box2& box, const std::vector<Eigen::Vector2f>& polygon) {
  if (polygon.empty()) return false;
  // The box's axes.
  const Box2 b = boundsOf(polygon);
  if (b.x1 < box.x0 || b.x0 > box.x1 || b.y1 < box.y0 || b.y0 > box.y1) return false;
  if (polygon.size() < 2) return true;
  // The polygon's edge normals (for a segment, its one normal).
  const std::array<Eigen::Vector2f, 4> corners = {
      Eigen::Vector2f(box.x0, box.y0), Eigen::Vector2f(box.x1, box.y0),
      Eigen::Vector2f(box.x1, box.y1), Eigen::Vector2f(box.x0, box.y1)};
  const std::size_t edges = polygon.size() == 2 ? 1 : polygon.size();
  for (std::size_t i = 0; i < edges; ++i) {
    const Eigen::Vector2f& a = polygon[i];
    const Eigen::Vector2f& c = polygon[(i + 1) % polygon.size()];
    const Eigen::Vector2f n(c.y() - a.y(), a.x() - c.x());
    if (n.isZero()) continue;
    float plo = std::numeric_limits<float>::infinity(), phi = -plo;
    for (const Eigen::Vector2f& q : polygon) {
      const float d = n.dot(q);
      plo = std::min(plo, d);
      phi = std::max(phi, d);
    }
    float blo = std::numeric_limits<float>::infinity(), bhi = -blo;
    for (const Eigen::Vector2f& q : corners) {
      const float d = n.dot(q);
      blo = std::min(blo, d);
      bhi = std::max(bhi, d);
    }
    if (bhi < plo || blo > phi) return false;
  }
  return true;
}

float boxToPolygon(const Box2& box, const std::vector<Eigen::Vector2f>& polygon) {
  if (polygon.empty()) return std::numeric_limits<float>::infinity();
  if (boxMeetsPolygon(box, polygon)) return 0.0f;
  // Two convex sets apart are nearest between a vertex of one and an edge of the other.
  float best = std::numeric_limits<float>::infinity();  // squared
  for (const Eigen::Vector2f& q : polygon) {
    const float dx = std::max({box.x0 - q.x(), 0.0f, q.x() - box.x1});
    const float dy = std::max({box.y0 - q.y(), 0.0f, q.y() - box.y1});
    best = std::min(best, dx * dx + dy * dy);
  }
  if (polygon.size() >= 2) {
    const std::array<Eigen::Vector2f, 4> corners = {
        Eigen::Vector2f(box.x0, box.y0), Eigen::Vector2f(box.x1, box.y0),
        Eigen::Vector2f(box.x1, box.y1), Eigen::Vector2f(box.x0, box.y1)};
    const std::size_t edges = polygon.size() == 2 ? 1 : polygon.size();
    for (std::size_t i = 0; i < edges; ++i) {
      const Eigen::Vector2f& a = polygon[i];
      const Eigen::Vector2f ab = polygon[(i + 1) % polygon.size()] - a;
      const float len2 = ab.squaredNorm();
      for (const Eigen::Vector2f& c : corners) {
        const float h = len2 > 0 ? std::clamp((c - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
        best = std::min(best, (c - (a + h * ab)).squaredNorm());
      }
    }
  }
  return std::sqrt(best);
}

std::vector<Eigen::Vector2f> grownPolygon(const std::vector<Eigen::Vector2f>& polygon,
                                          float margin) {
  if (!(margin > 0.0f)) return polygon;
  const float r = margin / std::cos(std::numbers::pi_v<float> / 8.0f);
  std::vector<Eigen::Vector2f> points;
  points.reserve(8 * polygon.size());
  for (const Eigen::Vector2f& q : polygon)
    for (int k = 0; k < 8; ++k) {
      const float a = float(k) * std::numbers::pi_v<float> / 4.0f;
      points.push_back(q + r * Eigen::Vector2f(std::cos(a), std::sin(a)));
    }
  return convexHull(std::move(points));
}

std::vector<Eigen::Vector2f> thickSegment(const Eigen::Vector2f& a, const Eigen::Vector2f& b,
                                          float half_width) {
  const Eigen::Vector2f d = b - a;
  const float len = d.norm();
  const Eigen::Vector2f u = len > 1e-6f ? Eigen::Vector2f(d / len) : Eigen::Vector2f(1, 0);
  const Eigen::Vector2f n(-u.y(), u.x());
  const Eigen::Vector2f p = a - half_width * u, q = b + half_width * u;
  return {p - half_width * n, q - half_width * n, q + half_width * n, p + half_width * n};
}

std::vector<Eigen::Vector2f> discPolygon(const Eigen::Vector2f& centre, float radius) {
  constexpr int kSides = 12;
  const float r = radius / std::cos(std::numbers::pi_v<float> / float(kSides));
  std::vector<Eigen::Vector2f> p;
  p.reserve(kSides);
  for (int k = 0; k < kSides; ++k) {
    const float a = 2.0f * std::numbers::pi_v<float> * float(k) / float(kSides);
    p.push_back(centre + r * Eigen::Vector2f(std::cos(a), std::sin(a)));
  }
  return p;
}

Box2 boundsOf(const std::vector<Eigen::Vector2f>& points) {
  if (points.empty()) return {};
  Box2 b{points[0].x(), points[0].y(), points[0].x(), points[0].y()};
  for (const Eigen::Vector2f& q : points) {
    b.x0 = std::min(b.x0, q.x());
    b.y0 = std::min(b.y0, q.y());
    b.x1 = std::max(b.x1, q.x());
    b.y1 = std::max(b.y1, q.y());
  }
  return b;
}

}  // namespace kinviz::render
