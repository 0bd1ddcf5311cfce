#include "render/finish/labels/label_halo.hpp"

#include <algorithm>

namespace kinviz::render {

LabelHalo labelHalo(const Text& text, const DrawList& list, float size_px) {
  LabelHalo h;
  if (!text.halo) return h;
  h.color = text.halo_color;
  if (list.transparent) {
    h.px = kThinHaloPerSize * size_px;
    h.color.a = std::min(h.color.a, kThinHaloAlpha);
  } else {
    h.px = kHaloPerSize * size_px;
  }
  return h;
}

}  // namespace kinviz::render
