#pragma once
// A URDF robot as the scene layer's descriptions (docs/urdf.md): read by urdfdom, located by
// urdf_xml.hpp, and turned into what a scene file would say. Each link is a frame of its name
// (the root link on I, each other link on its parent joint's parent link), placed by the joint's
// <origin> (xyz, rpy = R_z(yaw) R_y(pitch) R_x(roll)) and moved by the joint: revolute and
// continuous -> revolute, prismatic -> prismatic (about / along <axis>, a coordinate named as the
// joint), fixed -> fixed, floating -> free (JOINT.x, .y, .z, .yaw, .pitch, .roll; zyx), planar
// (axis z) -> planar (JOINT.x, .y, .theta); a <mimic> joint follows its joint exactly (q = k q_j +
// c). Each <inertial> is its link frame's inertia (mass, com at the inertial origin, the tensor
// turned into the link's axes); each <visual> box, cylinder or sphere a body with its origin and
// material colour, each mesh a mesh body of its resolved file (loaded by mesh/mesh_cache.hpp). Bad
// input is a SceneError at its line.

#include <optional>
#include <string>
#include <vector>

#include "kinematics/scene/figure/body_spec.hpp"
#include "kinematics/scene/scene_bodies.hpp"
#include "kinematics/scene/scene_frames.hpp"

namespace kinviz {

/// Where a URDF's mesh files are looked for besides its own folder (docs/urdf.md).
struct UrdfOptions {
  std::vector<std::string> package_paths;  ///< --package-path, in order (then ROS_PACKAGE_PATH)
};

/// A joint's <limit> on its coordinate (revolute, prismatic).
struct UrdfLimit {
  std::string coordinate;
  double lower = 0.0, upper = 0.0;
  int line = 1;  ///< the <limit> element
};

/// The robot of one URDF file.
struct UrdfRobot {
  std::string source;                    ///< the file name, for messages
  std::string name;                      ///< <robot name=...>
  std::string root;                      ///< the root link (a frame fixed on I)
  std::vector<FrameDescription> frames;  ///< one per link, parents first
  std::vector<BodyDescription> bodies;   ///< the visuals: box, cylinder, sphere and mesh bodies
  std::vector<UrdfLimit> limits;
  std::vector<std::string> joints;  ///< the joints that move (coordinates), in file order
  std::vector<std::string> notes;   ///< what the file uses that kinviz ignores
};

/// Reads the URDF file at `path` (`source` names it in messages). Throws SceneError.
UrdfRobot readUrdf(const std::string& path, const std::string& source, const UrdfOptions& options);

/// Largest URDF file kinviz reads, in bytes (docs/limits.md).
inline constexpr std::size_t kMaxUrdfFileBytes = 16u << 20;

}  // namespace kinviz
