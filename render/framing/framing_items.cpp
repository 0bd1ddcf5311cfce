#include "render/framing/framing_items.hpp"

#include <algorithm>
#include <cmath>

#include "kinematics/scene/mesh/triangle_mesh.hpp"
#include "render/finish/labels/label_halo.hpp"
#include "render/finish/msaa_regions.hpp"
#include "render/finish/picture.hpp"
#include "render/finish/screen_geometry.hpp"
#include "render/text/text_layout.hpp"

namespace kinviz::render {

namespace {

constexpr float kTwoPi = 6.28318530717958647692f;
// Points on each rim circle of a round solid: the silhouette is within 1 - cos(7.5 deg) of it.
constexpr int kRimSamples = 24;

Box2 around(const Eigen::Vector2f& p, float r) {
  return {p.x() - r, p.y() - r, p.x() + r, p.y() + r};
}

Box2 around(float r) {
  return around(Eigen::Vector2f::Zero(), r);
}

// The key of a label's layout: its spans, size, alignment and halo.
std::string layoutKey(const Text& t, float size) {
  std::string key =
      std::to_string(size) + "|" + std::to_string(int(t.align)) + "|" + (t.halo ? "h" : "-");
  for (const TextSpan& s : t.spans)
    key += "|" + std::to_string(int(s.script)) + (s.bold ? "b" : "") + (s.italic ? "i" : "") + ":" +
           s.text;
  return key;
}

}  // namespace

std::vector<Eigen::Vector3f> silhouettePoints(const Mesh& m, const Camera& camera) {
  const Eigen::Matrix4f view = camera.view();
  const Eigen::Vector3f right = view.block<1, 3>(0, 0).transpose();
  const Eigen::Vector3f up = view.block<1, 3>(1, 0).transpose();
  std::vector<Eigen::Vector3f> out;
  const float r = m.size.x();
  const auto local = [&](float x, float y, float z) {
    out.push_back(m.pose * Eigen::Vector3f(x, y, z));
  };
  const auto rim = [&](float z) {
    for (int k = 0; k < kRimSamples; ++k) {
      const float t = kTwoPi * float(k) / float(kRimSamples);
      local(r * std::cos(t), r * std::sin(t), z);
    }
  };
  // A sphere's silhouette: its centre plus and minus the radius across the view.
  const auto ball = [&](const Eigen::Vector3f& centre) {
    for (const Eigen::Vector3f& d : {right, Eigen::Vector3f(-right), up, Eigen::Vector3f(-up)})
      out.push_back(centre + r * d);
  };
  switch (m.shape) {
    case Shape::Triangles:
      if (m.triangles)
        for (const Eigen::Vector3f& q : m.triangles->support_points) out.push_back(m.pose * q);
      break;
    case Shape::Box:
      for (int c = 0; c < 8; ++c)
        local((c & 1 ? 0.5f : -0.5f) * m.size.x(), (c & 2 ? 0.5f : -0.5f) * m.size.y(),
              (c & 4 ? 0.5f : -0.5f) * m.size.z());
      break;
    case Shape::Cylinder:
      rim(-0.5f * m.size.z());
      rim(0.5f * m.size.z());
      break;
    case Shape::Cone:
      rim(0.0f);
      local(0, 0, m.size.z());
      break;
    case Shape::Sphere:
      ball(m.pose.translation());
      break;
    case Shape::Capsule:
      ball(m.pose * Eigen::Vector3f(0, 0, -0.5f * m.size.z()));
      ball(m.pose * Eigen::Vector3f(0, 0, 0.5f * m.size.z()));
      break;
  }
  return out;
}

void FramingCollector::add(const DrawList& list) {
  const Projector p(list);
  const float scale = list.scale;
  const Camera& cam = list.camera;

  for (const Arrow& a : list.arrows) {
    const ScreenArrow s = screenArrow(a, p);
    if (!s.visible || s.outline.empty()) {
      const float r = std::max(a.head_px, a.width_px) * scale;
      items_.push_back({a.tail, around(r)});
      items_.push_back({a.head, around(r)});
      continue;
    }
    // Each corner of the outline relative to the nearer end, grown by the outline ring.
    for (const Eigen::Vector2f& q : s.outline) {
      const bool at_tip = (q - s.tip).squaredNorm() < (q - s.tail).squaredNorm();
      items_.push_back(
          {at_tip ? a.head : a.tail, around(q - (at_tip ? s.tip : s.tail), s.outline_px)});
    }
  }

  for (const Marker& m : list.markers) {
    const ScreenMarker s = screenMarker(m, p);
    float r = s.radius + s.outline_px;
    if (m.shape == MarkerShape::Icr) r = std::max(r, 1.3f * s.radius + s.line_half_width);
    if (m.shape == MarkerShape::Cross) r = 0.7072f * s.radius + s.line_half_width;
    items_.push_back({m.position, around(r)});
  }

  for (const Polyline& l : list.polylines) {
    if (l.backdrop) continue;
    const float r = 0.5f * l.width_px * scale + 0.5f * scale;
    for (const Eigen::Vector3f& q : l.points) items_.push_back({q, around(r)});
  }

  for (const Mesh& m : list.meshes) {
    if (!isDrawable(m)) continue;
    for (const Eigen::Vector3f& q : silhouettePoints(m, cam))
      items_.push_back({q, around(1.5f * scale)});
  }

  if (!fonts_) return;
  for (const Text& t : list.texts) {
    const float size = t.size_px * scale;
    if (t.screen_space || !(size > 0.0f) || t.spans.empty()) continue;
    const std::string key = layoutKey(t, size);
    auto it = label_boxes_.find(key);
    if (it == label_boxes_.end()) {
      const TextLayout layout = layoutText(t.spans, size, t.align, *fonts_);
      // As the finishing pass keeps it inside the image: the ink box with the halo and a pixel.
      const float margin = labelHalo(t, list, size).px + 1.0f;
      Box2 box{layout.ink_x0 - margin, layout.ink_y0 - margin, layout.ink_x1 + margin,
               layout.ink_y1 + margin};
      if (layout.glyphs.empty()) box = {1, 1, 0, 0};  // nothing to show: marked empty
      it = label_boxes_.emplace(key, box).first;
    }
    const Box2& b = it->second;
    if (b.x0 > b.x1) continue;
    const Eigen::Vector2f o = t.offset_px * scale;
    items_.push_back({t.anchor, {b.x0 + o.x(), b.y0 + o.y(), b.x1 + o.x(), b.y1 + o.y()}});
  }
}

}  // namespace kinviz::render
