#include "render/view/annotations/annotation_view.hpp"

#include <algorithm>
#include <cmath>

#include "render/text/label_markup.hpp"
#include "render/view/annotations/annotation_parts.hpp"

namespace kinviz::render {

namespace {

constexpr float kTextPx = 18.0f;
constexpr float kTitlePx = 24.0f;
constexpr float kCaptionPx = 17.0f;
constexpr float kPointLabelPx = 21.0f;
constexpr float kImagePadPx = 14.0f;

Eigen::Vector3d unitOr(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  return v.norm() > 1e-12 ? Eigen::Vector3d(v.normalized()) : fallback;
}

// Text on the image: anchored in output pixels.
Text screenText(const std::vector<TextSpan>& spans, float x, float y, float size, Align align,
                const Palette& pal) {
  Text t;
  t.spans = spans;
  t.screen_space = true;
  t.anchor = Eigen::Vector3f(x, y, 0);
  t.size_px = size;
  t.color = pal.text;
  t.halo_color = pal.halo;
  t.align = align;
  return t;
}

void addImageText(DrawList& list, const Annotation& a, const Palette& pal) {
  const float k = list.scale, W = float(list.width), H = float(list.height);
  const float pad = kImagePadPx * k;
  std::vector<TextSpan> spans = parseLabel(a.label);
  float x = 0, y = 0, size = kTextPx;
  Align align = Align::Left;
  if (a.type == AnnotationType::Title) {
    for (TextSpan& s : spans) s.bold = true;
    size = kTitlePx;
    x = 0.5f * W;
    y = pad + 0.75f * size * k;
    align = Align::Center;
  } else if (a.type == AnnotationType::Caption) {
    size = kCaptionPx;
    x = 0.5f * W;
    y = H - pad - 0.3f * size * k;
    align = Align::Center;
  } else if (a.image) {
    x = float(a.image->x()) * W;
    y = float(a.image->y()) * H;
  } else {
    const bool right = a.corner == ImageCorner::TopRight || a.corner == ImageCorner::BottomRight;
    const bool bottom = a.corner == ImageCorner::BottomLeft || a.corner == ImageCorner::BottomRight;
    x = right ? W - pad : pad;
    y = bottom ? H - pad - 0.3f * size * k : pad + 0.75f * size * k;
    align = right ? Align::Right : Align::Left;
  }
  Text t = screenText(spans, x, y, size, align, pal);
  t.offset_px = a.offset_px.cast<float>();
  list.texts.push_back(t);
}

}  // namespace

Eigen::Vector3d AnnotationContext::place(const AnnotationPlace& p) const {
  const Model& m = scene.model;
  switch (p.kind) {
    case AnnotationPlace::Kind::Point:
      return pointState(m, data, p.index).I_r_OP;
    case AnnotationPlace::Kind::Frame:
      return frameState(m, data, p.index).I_r_ON;
    case AnnotationPlace::Kind::Fixed:
      break;
  }
  return p.position;
}

Eigen::Vector3d AnnotationContext::direction(const AnnotationDirection& d) const {
  const Model& m = scene.model;
  switch (d.kind) {
    case AnnotationDirection::Kind::FrameAxis:
      return d.sign * frameState(m, data, d.frame).R_IN.col(d.axis);
    case AnnotationDirection::Kind::Line:
      return pointState(m, data, d.to).I_r_OP - pointState(m, data, d.from).I_r_OP;
    case AnnotationDirection::Kind::Vector: {
      const VectorSpec& v = m.vectors[std::size_t(d.vector)];
      return pointState(m, data, v.to).I_r_OP - pointState(m, data, v.from).I_r_OP;
    }
    case AnnotationDirection::Kind::Velocity:
      return pointState(m, data, d.point).I_v_P;
    case AnnotationDirection::Kind::Acceleration:
      return pointState(m, data, d.point).I_a_P;
  }
  return Eigen::Vector3d::Zero();
}

Eigen::Vector3d AnnotationContext::vertexOf(const AnnotationDirection& d) const {
  const Model& m = scene.model;
  switch (d.kind) {
    case AnnotationDirection::Kind::FrameAxis:
      return frameState(m, data, d.frame).I_r_ON;
    case AnnotationDirection::Kind::Line:
      return pointState(m, data, d.from).I_r_OP;
    case AnnotationDirection::Kind::Vector:
      return pointState(m, data, m.vectors[std::size_t(d.vector)].from).I_r_OP;
    case AnnotationDirection::Kind::Velocity:
    case AnnotationDirection::Kind::Acceleration:
      return pointState(m, data, d.point).I_r_OP;
  }
  return Eigen::Vector3d::Zero();
}

Polyline annotationLine(const std::vector<Eigen::Vector3d>& points, const Color& color,
                        float width_px, bool on_top) {
  Polyline l;
  for (const auto& p : points) l.points.push_back(p.cast<float>());
  l.color = color;
  l.width_px = width_px;
  l.on_top = on_top;
  l.label_obstacle = true;
  return l;
}

void addHatches(DrawList& list, const AnnotationContext& c, const Eigen::Vector3d& from,
                const Eigen::Vector3d& to, const Eigen::Vector3d& side) {
  const Eigen::Vector3d d = to - from;
  const double length = d.norm();
  if (!(length > 0.0) || !std::isfinite(length) || !(c.px > 0.0)) return;
  const Eigen::Vector3d u = d / length;
  // At most kMaxHatches: a line far longer than the picture gets wider spacing.
  const double spacing = std::max(double(kHatchSpacingPx) * c.px, length / kMaxHatches),
               h = kHatchLengthPx * c.px;
  // "/////" seen with the side below: each hatch goes back along the line and out to the side.
  const Eigen::Vector3d stroke = (side - u).normalized() * h;
  const int n = int(std::clamp(std::floor(length / spacing), 1.0, kMaxHatches));
  const double start = 0.5 * (length - (n - 1) * spacing);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = from + u * (start + i * spacing) + c.under;
    list.polylines.push_back(annotationLine({p, p + stroke}, c.pal.text, kHatchLinePx, false));
  }
}

Text annotationText(const std::string& markup, const Eigen::Vector3d& anchor,
                    const Eigen::Vector2f& offset_px, const AnnotationContext& c, ItemRef item,
                    Align align) {
  return annotationText(parseLabel(markup), anchor, offset_px, c, item, align);
}

Text annotationText(std::vector<TextSpan> spans, const Eigen::Vector3d& anchor,
                    const Eigen::Vector2f& offset_px, const AnnotationContext& c, ItemRef item,
                    Align align) {
  Text t;
  t.spans = std::move(spans);
  t.anchor = anchor.cast<float>();
  t.offset_px = offset_px;
  t.size_px = kAnnotationLabelPx;
  t.color = c.pal.text;
  t.halo_color = c.pal.halo;
  t.align = align;
  t.names = item;
  return t;
}

std::vector<Eigen::Vector3d> arcPoints(const Eigen::Vector3d& centre, const Eigen::Vector3d& start,
                                       const Eigen::Vector3d& normal, double angle, double radius) {
  constexpr double kTurn = 6.283185307179586;
  if (!std::isfinite(angle) || !std::isfinite(radius)) return {};
  const Eigen::Vector3d across = normal.cross(start);
  const int n = int(std::clamp(std::ceil(std::abs(angle) / kTurn * 96.0), 2.0, 4000.0));
  const bool spiral = std::abs(angle) > kTurn;
  std::vector<Eigen::Vector3d> points;
  points.reserve(std::size_t(n) + 1);
  for (int k = 0; k <= n; ++k) {
    const double phi = angle * double(k) / double(n);
    const double r = spiral ? radius * (1.0 + 0.1 * std::abs(phi) / kTurn) : radius;
    points.push_back(centre + r * (std::cos(phi) * start + std::sin(phi) * across));
  }
  return points;
}

void addAnnotations(DrawList& list, const kinviz::Scene& scene, const Data& data,
                    const MotionSamples& motion, const Palette& palette) {
  if (scene.annotations.empty()) return;
  const Camera& cam = list.camera;
  const Eigen::Vector3d view =
      unitOr((cam.eye - cam.target).cast<double>(), Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d up = unitOr(cam.up.cast<double>() - cam.up.cast<double>().dot(view) * view,
                                    unitOr(view.unitOrthogonal(), Eigen::Vector3d::UnitY()));
  AnnotationContext c{scene, data, motion, palette, view, up, up.cross(view)};
  c.px = double(cam.worldPerPixel(cam.target, list.height)) * double(list.scale);
  if (scene.show.planar) {
    c.lift = view * (0.05 * motion.characteristic);
    c.under = -view * (0.01 * motion.characteristic);
  }
  for (const Annotation& a : scene.annotations) {
    switch (a.type) {
      case AnnotationType::Angle:
        addAngle(list, c, a);
        break;
      case AnnotationType::JointAngle:
        addJointAngle(list, c, a);
        break;
      case AnnotationType::RightAngle:
        addRightAngle(list, c, a);
        break;
      case AnnotationType::Dimension:
        addDimension(list, c, a);
        break;
      case AnnotationType::Ground:
        addGround(list, c, a);
        break;
      case AnnotationType::Pin:
        addPin(list, c, a);
        break;
      case AnnotationType::SliderGuide:
        addSliderGuide(list, c, a);
        break;
      case AnnotationType::PointLabel: {
        Text t = annotationText(a.label, pointState(scene.model, data, a.point).I_r_OP,
                                Eigen::Vector2f(12, -12), c, {}, Align::Left);
        t.size_px = kPointLabelPx;
        list.texts.push_back(t);
        break;
      }
      case AnnotationType::Text:
        if (a.has_at) {
          Text t =
              annotationText(a.label, c.place(a.at), a.offset_px.cast<float>(), c, {}, Align::Left);
          t.size_px = kTextPx;
          list.texts.push_back(t);
        } else {
          addImageText(list, a, palette);
        }
        break;
      case AnnotationType::Title:
      case AnnotationType::Caption:
        addImageText(list, a, palette);
        break;
    }
  }
}

}  // namespace kinviz::render
