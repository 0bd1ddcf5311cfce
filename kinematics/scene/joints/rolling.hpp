#pragma once
// Rolling joints: a wheel of `radius` rolling without slipping, its one coordinate the angle it
// has turned (FRAME.angle unless `coordinate` names it). `rolling` rolls along the line `along`
// of the parent frame (x by default) turning about `axis` (z by default), which must be
// perpendicular; `rolling_on_circle` rolls on the `side` (outside or inside) of a fixed circle
// of `circle_radius` (kinematics/multibody/rolling_on_circle.hpp). The travel, carrier and spin
// coordinates follow the angle.

#include <yaml-cpp/yaml.h>

#include <string>

#include "kinematics/scene/joints/joint.hpp"

namespace kinviz {

/// Reads the keys of a rolling or rolling_on_circle joint mapping `joint` into `d`.
void readRollingJoint(const YAML::Node& joint, const std::string& what, JointDescription& d,
                      const YamlReader& r);

/// Adds the joint's angle, the coordinates linked to it and the two nodes to `nodes`.
void buildRollingJoint(const JointDescription& j, const Frame& frame, const std::string& what,
                       JointNodes& nodes, BuildContext& b);

}  // namespace kinviz
