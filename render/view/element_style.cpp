#include "render/view/element_style.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "render/text/label_markup.hpp"

namespace kinviz::render {

const ElementStyle* styleOf(const std::map<int, ElementStyle>& styles, int index) {
  const auto it = styles.find(index);
  return it == styles.end() ? nullptr : &it->second;
}

Color styledColor(const Color& base, const ElementStyle* style) {
  if (!style) return base;
  Color c = base;
  if (style->color)
    c = {(*style->color)[0], (*style->color)[1], (*style->color)[2], (*style->color)[3] * base.a};
  if (style->opacity) c.a *= *style->opacity;
  return c;
}

ElementStyle frameStyle(const ElementStyle* own, const GhostStyle& ghost, const Color& ghost_grey) {
  ElementStyle s = own ? *own : ElementStyle{};
  if (!s.ghost) return s;
  s.single_colour_triad = true;
  if (!s.color) {
    s.color = ghost.color ? *ghost.color
                          : std::array<float, 4>{ghost_grey.r, ghost_grey.g, ghost_grey.b, 1.0f};
  }
  s.opacity = s.opacity.value_or(1.0f) * ghost.opacity;
  if (!s.dash_px) s.dash_px = ghost.dash_px;
  return s;
}

void stylePolyline(Polyline& line, const ElementStyle* style) {
  if (!style) return;
  line.color = styledColor(line.color, style);
  if (style->width_px) line.width_px = *style->width_px;
  if (style->dash_px) {
    line.dash_pattern_px = *style->dash_px;
    line.dashed = false;
  }
}

void styleMarker(Marker& marker, const ElementStyle* style) {
  if (!style) return;
  marker.color = styledColor(marker.color, style);
  if (style->width_px) marker.size_px = *style->width_px;
}

void styleMesh(Mesh& mesh, const ElementStyle* style, const GhostStyle& ghost) {
  if (!style) return;
  mesh.color = styledColor(mesh.color, style);
  if (style->ghost) {
    mesh.color.a *= ghost.opacity;
    mesh.outline = false;
  }
}

std::size_t addStyledArrow(DrawList& list, Arrow arrow, const ElementStyle* style,
                           float world_per_px) {
  if (style) {
    arrow.color = styledColor(arrow.color, style);
    if (style->width_px) {
      const float k = arrow.width_px > 0.0f ? *style->width_px / arrow.width_px : 1.0f;
      arrow.width_px = *style->width_px;
      arrow.head_px *= std::clamp(k, 0.6f, 2.0f);
    }
  }
  const Eigen::Vector3f d = arrow.head - arrow.tail;
  const float length = d.norm();
  const float head = arrow.head_px * world_per_px;
  if (style && style->dash_px && !style->dash_px->empty() && length > 1.5f * head &&
      std::isfinite(length)) {
    const Eigen::Vector3f u = d / length;
    Polyline shaft;
    shaft.points = {arrow.tail, arrow.head - u * (0.8f * head)};
    shaft.color = arrow.color;
    shaft.width_px = arrow.width_px;
    shaft.dash_pattern_px = *style->dash_px;
    list.polylines.push_back(shaft);
    arrow.tail = arrow.head - u * head;
  }
  list.arrows.push_back(arrow);
  return list.arrows.size() - 1;
}

std::vector<TextSpan> ghostTimeLabel(double t, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f s", decimals, t);
  TextSpan var{"t", Script::Normal, false, true, true};
  TextSpan rest{std::string(" = ") + buf, Script::Normal, false, false, true};
  return {var, rest};
}

std::vector<TextSpan> ghostValueLabel(const GhostStyle& ghost, double q) {
  char buf[48];
  if (ghost.label_in_degrees) {
    const double deg = q * 180.0 / std::numbers::pi;
    const bool whole = std::abs(deg - std::round(deg)) < 0.05;
    std::snprintf(buf, sizeof buf, "%.*f", whole ? 0 : 1, whole ? std::round(deg) + 0.0 : deg);
  } else {
    std::snprintf(buf, sizeof buf, "%.2f", std::abs(q) < 0.005 ? 0.0 : q);
  }
  std::vector<TextSpan> out = parseLabel(ghost.label_markup);
  out.push_back(TextSpan{" = ", Script::Normal, false, false, true});
  for (TextSpan& s : quantityText(buf, ghost.label_in_degrees ? "deg" : "m"))
    out.push_back(std::move(s));
  return out;
}

void addGhostLabel(DrawList& list, std::size_t first_mesh, std::vector<TextSpan> spans,
                   const Color& color, const Color& halo) {
  std::size_t best = list.meshes.size();
  float best_y = 0;
  for (std::size_t i = first_mesh; i < list.meshes.size(); ++i) {
    const Eigen::Vector3f p =
        list.camera.project(list.meshes[i].pose.translation(), list.width, list.height);
    if (!p.allFinite()) continue;
    if (best == list.meshes.size() || p.y() < best_y) best = i, best_y = p.y();
  }
  if (best == list.meshes.size()) return;
  // Beyond the far end of a link (a capsule along its z), above the middle of anything else.
  const Mesh& mesh = list.meshes[best];
  const Eigen::Vector3f end =
      mesh.pose * Eigen::Vector3f(0, 0, 0.5f * mesh.size.z() + mesh.size.x());
  Text text;
  text.spans = std::move(spans);
  text.anchor = mesh.shape == Shape::Capsule ? end : mesh.pose.translation();
  text.offset_px = mesh.shape == Shape::Capsule ? Eigen::Vector2f(0, -10) : Eigen::Vector2f(0, -16);
  text.size_px = 15.0f;
  text.color = color;
  text.color.a *= 0.85f;
  text.halo_color = halo;
  text.align = Align::Center;
  text.names = {ItemKind::Mesh, int(best)};
  list.texts.push_back(text);
}

}  // namespace kinviz::render
