#include "render/view/view_parts.hpp"

#include <algorithm>

#include "render/text/label_markup.hpp"

namespace kinviz::render {

Color rgb(int hex, float a) {
  return {float((hex >> 16) & 0xff) / 255.f, float((hex >> 8) & 0xff) / 255.f,
          float(hex & 0xff) / 255.f, a};
}

Eigen::Vector3f f3(const Eigen::Vector3d& v) {
  return v.cast<float>();
}

Text label(const std::vector<TextSpan>& spans, const Eigen::Vector3f& anchor,
           const Eigen::Vector2f& offset, const Color& color, const Palette& pal, float size,
           Align align) {
  Text t;
  t.spans = spans;
  t.anchor = anchor;
  t.offset_px = offset;
  t.color = color;
  t.halo_color = pal.halo;
  t.size_px = size;
  t.align = align;
  return t;
}

std::vector<TextSpan> symbol(const std::string& name, const std::vector<std::string>& names,
                             bool bold) {
  return namedSymbol(name, names, bold);
}

std::vector<TextSpan> itemLabel(const std::map<int, LabelOverride>& labels, int key,
                                std::vector<TextSpan> generated) {
  const LabelOverride* own = findLabel(labels, key);
  if (!own) return generated;
  return own->hidden ? std::vector<TextSpan>{} : parseLabel(own->markup);
}

float shortArrowReach(float length_px, float scale) {
  return std::clamp(length_px / (24.0f * scale), 0.0f, 1.0f);
}

void names(DrawList& list, ItemKind kind, std::size_t index) {
  list.texts.back().names = {kind, int(index)};
}

const std::string& pointName(const Model& m, int p) {
  return m.points[p].label.empty() ? m.points[p].name : m.points[p].label;
}

const std::string& frameName(const Model& m, int f) {
  return m.frames[f].label.empty() ? m.frames[f].name : m.frames[f].label;
}

std::string bodyName(const Model& m, int f) {
  return f == 0 ? std::string("1") : frameName(m, f);
}

}  // namespace kinviz::render
