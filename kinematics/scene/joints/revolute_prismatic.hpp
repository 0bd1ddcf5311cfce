#pragma once
// Revolute and prismatic joints: one coordinate turning about or sliding along `axis` (a letter
// or a vector, z by default), named FRAME.angle or FRAME.position unless `coordinate` names it,
// moving by `motion` (scene_motion.hpp); `damping` is a dynamics key (scene_dynamics.hpp).

#include <yaml-cpp/yaml.h>

#include <string>

#include "kinematics/scene/joints/joint.hpp"

namespace kinviz {

/// Reads the keys of a revolute or prismatic joint mapping `joint` into `d`.
void readRevolutePrismaticJoint(const YAML::Node& joint, const std::string& what,
                                JointDescription& d, const YamlReader& r);

/// Adds the joint's coordinate and its one node to `nodes`.
void buildRevolutePrismaticJoint(const JointDescription& j, const Frame& frame,
                                 const std::string& what, JointNodes& nodes, BuildContext& b);

}  // namespace kinviz
