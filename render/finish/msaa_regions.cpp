#include "render/finish/msaa_regions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "kinematics/scene/mesh/triangle_mesh.hpp"

namespace kinviz::render {

namespace {

struct Interval {
  float x0, x1;
};

}  // namespace

std::pair<Eigen::Vector3f, Eigen::Vector3f> localBounds(const Mesh& m) {
  const Eigen::Vector3f& s = m.size;
  const float r = s.x();
  Eigen::Vector3f hi{r, r, r};  // sphere
  switch (m.shape) {
    case Shape::Triangles:
      if (!m.triangles) return {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
      return {m.triangles->lo, m.triangles->hi};
    case Shape::Box:
      return {-0.5f * s, 0.5f * s};
    case Shape::Cone:  // base at z = 0, apex at z = length
      return {Eigen::Vector3f(-r, -r, 0.0f), Eigen::Vector3f(r, r, s.z())};
    case Shape::Cylinder:
      hi.z() = 0.5f * s.z();
      break;
    case Shape::Capsule:
      hi.z() = 0.5f * s.z() + r;
      break;
    case Shape::Sphere:
      break;
  }
  return {-hi, hi};
}

bool isDrawable(const Mesh& mesh) {
  if (mesh.shape == Shape::Triangles && !mesh.triangles) return false;
  return mesh.size.allFinite() && mesh.size.minCoeff() > 0.0f && mesh.pose.matrix().allFinite() &&
         mesh.color.a > 0.0f;
}

std::vector<PixelRect> solidRegions(const DrawList& list, int width, int height, float margin_px,
                                    int band_px) {
  if (width < 1 || height < 1) return {};
  band_px = std::max(1, band_px);
  const int bands = (height + band_px - 1) / band_px;
  std::vector<std::vector<Interval>> columns(static_cast<std::size_t>(bands));
  const Eigen::Matrix4f view_proj =
      list.camera.projectionMatrix(float(width) / float(height)) * list.camera.view();
  const PixelRect whole{0, 0, width, height};
  bool any = false;

  for (const Mesh& m : list.meshes) {
    if (!isDrawable(m)) continue;
    const auto [lo, hi] = localBounds(m);
    std::array<Eigen::Vector2f, 8> px;
    float ymin = 1e30f, ymax = -1e30f;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3f local{(k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                                  (k & 4) ? hi.z() : lo.z()};
      const Eigen::Vector4f clip = view_proj * (m.pose * local).homogeneous();
      if (!(clip.w() > 1e-6f) || !clip.allFinite()) return {whole};  // reaches behind the eye
      const Eigen::Vector2f ndc = clip.head<2>() / clip.w();
      px[k] = {(ndc.x() * 0.5f + 0.5f) * float(width), (0.5f - ndc.y() * 0.5f) * float(height)};
      if (!px[k].allFinite() || px[k].cwiseAbs().maxCoeff() > 1e7f) return {whole};
      ymin = std::min(ymin, px[k].y());
      ymax = std::max(ymax, px[k].y());
    }
    const int b0 = std::max(0, int(std::floor((ymin - margin_px) / float(band_px))));
    const int b1 = std::min(bands - 1, int(std::floor((ymax + margin_px) / float(band_px))));
    for (int b = b0; b <= b1; ++b) {
      // The columns the projected box covers within the band grown by the margin: the box's
      // image is the convex hull of its corners, so the extreme columns lie on segments
      // between corners; clip each of the 28 segments to the band.
      const float s0 = float(b * band_px) - margin_px;
      const float s1 = float(std::min((b + 1) * band_px, height)) + margin_px;
      float x0 = 1e30f, x1 = -1e30f;
      for (int i = 0; i < 8; ++i) {
        for (int j = i; j < 8; ++j) {
          const Eigen::Vector2f a = px[i], d = px[j] - px[i];
          float t0 = 0.0f, t1 = 1.0f;
          if (d.y() == 0.0f) {
            if (a.y() < s0 || a.y() > s1) continue;
          } else {
            t0 = (s0 - a.y()) / d.y();
            t1 = (s1 - a.y()) / d.y();
            if (t0 > t1) std::swap(t0, t1);
            t0 = std::max(t0, 0.0f);
            t1 = std::min(t1, 1.0f);
            if (t0 > t1) continue;
          }
          const float xa = a.x() + t0 * d.x(), xb = a.x() + t1 * d.x();
          x0 = std::min({x0, xa, xb});
          x1 = std::max({x1, xa, xb});
        }
      }
      if (x1 < x0) continue;
      x0 = std::max(x0 - margin_px, 0.0f);
      x1 = std::min(x1 + margin_px, float(width));
      if (x1 <= x0) continue;
      columns[static_cast<std::size_t>(b)].push_back({x0, x1});
      any = true;
    }
  }
  if (!any) return {};

  // Per band: merge overlapping intervals (and ones closer than a band: another rectangle
  // costs more than a few extra pixels), snapped outwards to whole pixels. Then extend a
  // rectangle of the band above when the columns are the same.
  std::vector<PixelRect> out;
  std::vector<std::size_t> open, next_open;  // rectangles ending at the current band's top
  for (int b = 0; b < bands; ++b) {
    std::vector<Interval>& iv = columns[static_cast<std::size_t>(b)];
    std::sort(iv.begin(), iv.end(),
              [](const Interval& p, const Interval& q) { return p.x0 < q.x0; });
    const int y = b * band_px, h = std::min(band_px, height - y);
    next_open.clear();
    for (std::size_t i = 0; i < iv.size();) {
      float x1 = iv[i].x1;
      std::size_t j = i + 1;
      while (j < iv.size() && iv[j].x0 <= x1 + float(band_px)) x1 = std::max(x1, iv[j++].x1);
      const int ix0 = std::clamp(int(std::floor(iv[i].x0)), 0, width);
      const int ix1 = std::clamp(int(std::ceil(x1)), 0, width);
      i = j;
      if (ix1 <= ix0) continue;
      std::size_t found = out.size();
      for (std::size_t k : open) {
        if (out[k].x == ix0 && out[k].w == ix1 - ix0) found = k;
      }
      if (found < out.size()) {
        out[found].h += h;
      } else {
        found = out.size();
        out.push_back({ix0, y, ix1 - ix0, h});
      }
      next_open.push_back(found);
    }
    std::swap(open, next_open);
  }
  return out;
}

}  // namespace kinviz::render
