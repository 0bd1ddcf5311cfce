#pragma once
// The scene file's `labels:` mapping (docs/scene-format.md, "Labels"): the generated label of an
// item replaced by markup or left off (false), keyed by the item:
//
//   labels:
//     velocity.P_1: "v_1"                 # the velocity arrow of point P_1 (show: velocity)
//     acceleration.P: false               # no label on the acceleration of P
//     angular_velocity.B: "omega_B"       # frame B's angular velocity (show: angular_velocity)
//     icr.W: "I_{WG}"                     # the ICR of frame W (show: icr); "ICR" says ICR
//     velocity_sum.Q.base: "v_P"          # the copied v_P of the velocity sum at Q
//     velocity_sum.Q.relative: false      # its relative part (omega x r_PQ)
//     torque.theta1: "M_1"                # the joint torque of coordinate theta1 (show: torques)
//
// Read as text; built into Scene::labels (figure/label_overrides.hpp) once `show:` is built, so
// that a key names an item the pictures draw.

#include <yaml-cpp/yaml.h>

#include <vector>

#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

/// The top-level key of the labels mapping.
inline constexpr const char* kLabelsKey = "labels";

/// One `KEY: TEXT` or `KEY: false` as written.
struct LabelDescription {
  SourceText key;     ///< "velocity.P_1", at the key
  SourceText markup;  ///< the label (checked markup) unless hidden
  bool hidden = false;
};

/// Reads root["labels"] (if present) into `out`.
void readLabels(const YAML::Node& root, std::vector<LabelDescription>& out, const YamlReader& r);

/// Builds `labels` into b.scene.labels; call once `show:` is built. A key whose item is not
/// drawn, or that names no item, fails at the key with a "did you mean".
void buildLabels(const std::vector<LabelDescription>& labels, BuildContext& b);

}  // namespace kinviz
