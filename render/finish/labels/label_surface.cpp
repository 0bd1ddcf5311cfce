#include "render/finish/labels/label_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/finish/labels/label_halo.hpp"

namespace kinviz::render {
namespace {

float luminance(const Color& c) {
  const auto lin = [](float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
  };
  return 0.2126f * lin(c.r) + 0.7152f * lin(c.g) + 0.0722f * lin(c.b);
}

bool inside(const std::vector<Eigen::Vector2f>& polygon, const Eigen::Vector2f& p) {
  if (polygon.size() < 3) return false;
  // Convex: p is on the same side of every edge.
  float sign = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2f a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const float c = (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x();
    if (c == 0) continue;
    if (sign == 0) sign = c;
    if ((c > 0) != (sign > 0)) return false;
  }
  return true;
}

// The face drawn last (topmost) at p; nothing where it is a translucent face, an outline hull
// or no face at all.
const ShadedPolygon* topmostAt(const Eigen::Vector2f& p, const std::vector<ShadedPolygon>& faces) {
  for (auto it = faces.rbegin(); it != faces.rend(); ++it) {
    if (!inside(it->points, p)) continue;
    if (!it->opaque || it->hull) return nullptr;
    return &*it;
  }
  return nullptr;
}

bool overlaps(const Box2& a, const Box2& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

}  // namespace

float contrastRatio(const Color& a, const Color& b) {
  const float la = luminance(a), lb = luminance(b);
  return (std::max(la, lb) + 0.05f) / (std::min(la, lb) + 0.05f);
}

std::optional<Color> surfaceUnder(const Box2& box, const std::vector<ShadedPolygon>& faces) {
  const std::optional<SurfaceFaces> s = surfaceFacesUnder(box, faces);
  if (!s) return std::nullopt;
  return s->mean;
}

std::optional<SurfaceFaces> surfaceFacesUnder(const Box2& box,
                                              const std::vector<ShadedPolygon>& faces) {
  std::array<const ShadedPolygon*, 9> under{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const ShadedPolygon* face = topmostAt({box.x0 + (box.x1 - box.x0) * float(i) / 2.0f,
                                             box.y0 + (box.y1 - box.y0) * float(j) / 2.0f},
                                            faces);
      if (!face) return std::nullopt;
      under[std::size_t(3 * i + j)] = face;
    }
  }
  // The solid most of the box is on (a bar across a disc under a label leaves the disc), its
  // faces there averaged (a box's top and side).
  std::size_t best = 0, best_count = 0;
  for (std::size_t a = 0; a < under.size(); ++a) {
    const auto count = std::size_t(std::count_if(
        under.begin(), under.end(), [&](const auto* f) { return f->mesh == under[a]->mesh; }));
    if (count > best_count) {
      best = a;
      best_count = count;
    }
  }
  if (2 * best_count <= under.size()) return std::nullopt;
  SurfaceFaces s;
  s.mean = {0, 0, 0, 1};
  for (std::size_t k = 0; k < under.size(); ++k) {
    const ShadedPolygon* f = under[k];
    // Another solid across the box is read against where it lies under a third of it or more
    // (the label's end on a disc beside the stem it is on); a thinner one (a bar over a disc)
    // is cut by the halo.
    const bool own = f->mesh == under[best]->mesh;
    const auto on_it = std::count_if(under.begin(), under.end(),
                                     [&](const auto* g) { return g->mesh == f->mesh; });
    if ((own || on_it >= 3) && std::find(under.begin(), under.begin() + std::ptrdiff_t(k), f) ==
                                   under.begin() + std::ptrdiff_t(k))
      s.faces.push_back({f->color.r, f->color.g, f->color.b, 1});
    if (!own) continue;
    s.mean.r += f->color.r / float(best_count);
    s.mean.g += f->color.g / float(best_count);
    s.mean.b += f->color.b / float(best_count);
  }
  return s;
}

int pointsOnSolids(const Box2& box, const std::vector<ShadedPolygon>& faces, Color* mean) {
  int covered = 0;
  Color sum{0, 0, 0, 1};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const ShadedPolygon* face = topmostAt({box.x0 + (box.x1 - box.x0) * float(i) / 2.0f,
                                             box.y0 + (box.y1 - box.y0) * float(j) / 2.0f},
                                            faces);
      if (!face) continue;
      ++covered;
      sum = {sum.r + face->color.r, sum.g + face->color.g, sum.b + face->color.b, 1};
    }
  }
  if (mean && covered > 0)
    *mean = {sum.r / float(covered), sum.g / float(covered), sum.b / float(covered), 1};
  return covered;
}

Color standOut(const Color& color, const Color& surface, float ratio) {
  if (contrastRatio(color, surface) >= ratio) return color;
  const Color black{0, 0, 0, 1}, white{1, 1, 1, 1};
  const Color& toward =
      contrastRatio(black, surface) > contrastRatio(white, surface) ? black : white;
  const auto mix = [&](float s) {
    return Color{color.r + s * (toward.r - color.r), color.g + s * (toward.g - color.g),
                 color.b + s * (toward.b - color.b), color.a};
  };
  if (contrastRatio(mix(1.0f), surface) <= ratio) return mix(1.0f);
  float lo = 0, hi = 1;
  for (int i = 0; i < 30; ++i) {
    const float mid = 0.5f * (lo + hi);
    (contrastRatio(mix(mid), surface) < ratio ? lo : hi) = mid;
  }
  return mix(hi);
}

std::optional<Color> standOutOfAll(const Color& color, const std::vector<Color>& surfaces,
                                   float ratio) {
  std::vector<float> lum;
  lum.reserve(surfaces.size());
  for (const Color& c : surfaces) lum.push_back(luminance(c));
  const auto worst = [&](const Color& c) {
    const float l = luminance(c);
    float w = 21.0f;
    for (const float s : lum) w = std::min(w, (std::max(l, s) + 0.05f) / (std::min(l, s) + 0.05f));
    return w;
  };
  if (worst(color) >= ratio) return color;
  // Towards black or white, whichever stands out more from the worst face when all the way
  // there (as standOut); the other when that one does not get there.
  const Color black{0, 0, 0, 1}, white{1, 1, 1, 1};
  const bool dark_first = worst(black) >= worst(white);
  for (const Color& toward : {dark_first ? black : white, dark_first ? white : black}) {
    const auto mix = [&](float s) {
      return Color{color.r + s * (toward.r - color.r), color.g + s * (toward.g - color.g),
                   color.b + s * (toward.b - color.b), color.a};
    };
    // The worst contrast need not grow steadily on the way (text lighter than one face and
    // darker than another): the first of 32 steps that passes, then halving the step before it.
    constexpr int kSteps = 32;
    for (int k = 1; k <= kSteps; ++k) {
      float hi = float(k) / float(kSteps);
      if (worst(mix(hi)) < ratio) continue;
      float lo = float(k - 1) / float(kSteps);
      for (int i = 0; i < 20; ++i) {
        const float mid = 0.5f * (lo + hi);
        (worst(mix(mid)) < ratio ? lo : hi) = mid;
      }
      return mix(hi);
    }
  }
  return std::nullopt;
}

void suitLabelsToSurfaces(DrawList& list) {
  FinishedPicture& f = list.finished;
  // The halo's reach around the ink is on the surface too.
  const auto reachOf = [](const FinishedLabel& label) {
    return Box2{label.ink.x0 - label.halo_px, label.ink.y0 - label.halo_px,
                label.ink.x1 + label.halo_px, label.ink.y1 + label.halo_px};
  };
  // Only when some label lies on a solid's footprint are the solids shaded, and then only their
  // faces around the labels.
  bool any = false;
  std::vector<Box2> reaches;
  for (const FinishedLabel& label : f.labels) {
    if (label.halo_px <= 0) continue;
    reaches.push_back(reachOf(label));
    for (const ScreenSolid& s : f.solids) {
      if (s.hull.size() < 3) continue;
      Box2 b{s.hull[0].x(), s.hull[0].y(), s.hull[0].x(), s.hull[0].y()};
      for (const auto& p : s.hull)
        b = {std::min(b.x0, p.x()), std::min(b.y0, p.y()), std::max(b.x1, p.x()),
             std::max(b.y1, p.y())};
      any |= overlaps(b, label.ink);
    }
  }
  if (!any) return;
  const std::vector<ShadedPolygon> faces = shadedSolids(list, reaches);
  for (FinishedLabel& label : f.labels) {
    if (label.halo_px <= 0) continue;
    const Box2 reach = reachOf(label);
    const std::optional<SurfaceFaces> surface = surfaceFacesUnder(reach, faces);
    if (!surface) {
      // Mostly on solids but not on one (across a body's edge), where the theme's halo would
      // show as a patch on them: the thin outline, which separates the text from both. Mostly
      // on the background: the theme's halo.
      Color solids;
      const Color halo{label.halo_color.r, label.halo_color.g, label.halo_color.b, 1};
      if (pointsOnSolids(reach, faces, &solids) >= 5 &&
          contrastRatio(halo, solids) > kHaloPatchContrast)
        label.halo_px *= kThinHaloPerSize / kHaloPerSize;
      continue;
    }
    // Text that stands out from every face it covers and from the halo; where none does, the
    // theme's halo and colour.
    std::vector<Color> under = surface->faces;
    under.push_back(surface->mean);
    const std::optional<Color> text = standOutOfAll(label.color, under, kSurfaceTextContrast);
    if (!text) continue;
    label.halo_color = {surface->mean.r, surface->mean.g, surface->mean.b, label.halo_color.a};
    label.color = *text;
  }
}

}  // namespace kinviz::render
