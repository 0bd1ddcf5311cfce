#include "render/view/label_overrides_view.hpp"

#include <algorithm>

#include "render/text/label_markup.hpp"

namespace kinviz::render {

void applyLabelOverrides(DrawList& list, const SceneLabels& labels) {
  if (labels.items.empty()) return;
  for (Text& text : list.texts) {
    if (text.item_key.empty()) continue;
    const LabelOverride* own = findLabel(labels, text.item_key);
    if (!own) continue;
    if (own->hidden) {
      text.spans.clear();  // removed below
      continue;
    }
    if (own->markup) text.spans = parseLabel(*own->markup);
    const Eigen::Vector2f offset(float(own->offset_x), float(own->offset_y));
    text.hinted = own->side || !offset.isZero();
    if (own->side) {
      int x = 0, y = 0;
      labelSideDirection(*own->side, x, y);
      text.side = Eigen::Vector2f(float(x), float(y));
      text.offset_px = offset;
    } else {
      text.offset_px += offset;
    }
  }
  list.texts.erase(
      std::remove_if(list.texts.begin(), list.texts.end(),
                     [](const Text& t) { return !t.item_key.empty() && t.spans.empty(); }),
      list.texts.end());
}

}  // namespace kinviz::render
