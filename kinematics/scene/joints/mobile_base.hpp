#pragma once
// Mobile-base joints (kinematics/bases/): a base driving in the parent's xy plane, its pose
// (FRAME.x, FRAME.y, FRAME.theta) integrated from two input expressions of t. diff_drive: the
// `left` and `right` wheel speeds, wheels `track` apart; bicycle: `speed` and `steering`, axles
// `wheelbase` apart; ackermann: as bicycle, rear wheels `track` apart. All need `wheel_radius`;
// `initial` is the pose [x, y, theta] at the start.

#include <yaml-cpp/yaml.h>

#include <string>

#include "kinematics/scene/joints/joint.hpp"

namespace kinviz {

/// Reads the keys of a diff_drive, bicycle or ackermann joint mapping `joint` into `d`.
void readMobileBaseJoint(const YAML::Node& joint, const std::string& what, JointDescription& d,
                         const YamlReader& r);

/// Adds the mobile base to the model, its three pose coordinates and nodes to `nodes`.
void buildMobileBaseJoint(const JointDescription& j, const Frame& frame, const std::string& what,
                          JointNodes& nodes, BuildContext& b);

}  // namespace kinviz
