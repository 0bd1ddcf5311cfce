#pragma once
// Planar, spherical and free joints: several coordinates, named by `coordinates` or after the
// frame (FRAME.x, FRAME.y, FRAME.theta; FRAME.q1..q3 of the Euler angles, after FRAME.x, y, z of
// a free joint), their motions one per coordinate in `motion`. A spherical or free joint turns
// by the Euler angles of its `sequence` (intrinsic or extrinsic, z-y-x by default); with
// `intermediate_frames` the frames after the first and second rotation (FRAME' and FRAME'')
// become frames of the scene.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "kinematics/scene/joints/joint.hpp"

namespace kinviz {

/// Reads the keys of a planar, spherical or free joint mapping `joint` into `d`.
void readPlanarSphericalFreeJoint(const YAML::Node& joint, const std::string& what,
                                  JointDescription& d, const YamlReader& r);

/// Adds the joint's coordinates and nodes (translations, then the three rotations; side
/// branches for extrinsic intermediate frames) to `nodes`.
void buildPlanarSphericalFreeJoint(const JointDescription& j, const Frame& frame,
                                   const std::string& what, JointNodes& nodes, BuildContext& b);

/// The names of the intermediate frames the joint `j` of frame `frame_name` adds (NAME' and
/// NAME''), if any.
std::vector<std::string> intermediateFrameNames(const std::string& frame_name,
                                                const JointDescription& j);

}  // namespace kinviz
