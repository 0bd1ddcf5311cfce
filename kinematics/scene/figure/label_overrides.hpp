#pragma once
// The labels the scene file sets in place of the generated ones (`labels:` in the scene file,
// kinematics/scene/scene_labels.hpp): for each labelled item, its own markup or no label.

#include <map>
#include <string>

namespace kinviz {

/// One item's label as the scene sets it.
struct LabelOverride {
  bool hidden = false;  ///< `false`: the item has no label
  std::string markup;   ///< else its label (render/text/label_markup.hpp)
};

/// The labels set by the scene, keyed by the item's point, frame or coordinate index.
struct SceneLabels {
  std::map<int, LabelOverride> velocity;          ///< points (show: velocity)
  std::map<int, LabelOverride> acceleration;      ///< points (show: acceleration)
  std::map<int, LabelOverride> angular_velocity;  ///< frames (show: angular_velocity)
  std::map<int, LabelOverride> icr;               ///< frames (show: icr)
  std::map<int, LabelOverride> sum_base;          ///< points Q of a velocity sum: its copied v_P
  std::map<int, LabelOverride> sum_relative;      ///< points Q of a velocity sum: omega x r_PQ
  std::map<int, LabelOverride> torque;            ///< coordinates (show: torques)
};

/// The override of `key` in `labels`, or nullptr.
inline const LabelOverride* findLabel(const std::map<int, LabelOverride>& labels, int key) {
  const auto it = labels.find(key);
  return it == labels.end() ? nullptr : &it->second;
}

}  // namespace kinviz
