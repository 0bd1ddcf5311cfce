#pragma once
// The labels the scene file sets in place of the generated ones (`labels:` in the scene file,
// kinematics/scene/scene_labels.hpp): for each labelled item, by its key ("velocity.P_1",
// "point.P", "icr.W"), its own markup or no label, and where it goes: a side of its item in
// TikZ's words (above, below left, ...) and an offset in pixels.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace kinviz {

/// A side of the item a label names, as TikZ names them: the label's box lies wholly on that
/// side of the item's point (above: its bottom edge above the point).
enum class LabelSide { Above, Below, Left, Right, AboveLeft, AboveRight, BelowLeft, BelowRight };

/// The side's name as written ("above left"), and every name in order.
const char* labelSideName(LabelSide side);
const std::vector<std::string>& labelSideNames();
/// The side named `name`, or nullopt.
std::optional<LabelSide> labelSideNamed(const std::string& name);
/// The side's direction on the picture: x right, y down, each component -1, 0 or 1.
void labelSideDirection(LabelSide side, int& x, int& y);

/// One item's label as the scene sets it.
struct LabelOverride {
  bool hidden = false;  ///< `false`: the item has no label
  std::optional<std::string>
      markup;  ///< its label (render/text/label_markup.hpp), else the generated one
  std::optional<LabelSide> side;      ///< on this side of its item, else where it is generated
  double offset_x = 0, offset_y = 0;  ///< moved by this many pixels (x right, y down)
};

/// The labels set by the scene, keyed as the scene file writes them.
struct SceneLabels {
  std::map<std::string, LabelOverride> items;
};

/// The override of the item `key` in `labels`, or nullptr.
inline const LabelOverride* findLabel(const SceneLabels& labels, const std::string& key) {
  const auto it = labels.items.find(key);
  return it == labels.items.end() ? nullptr : &it->second;
}

}  // namespace kinviz
