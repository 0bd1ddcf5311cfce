#pragma once
// A URDF file as XML, before urdfdom reads it (docs/urdf.md): the elements' line numbers for
// messages (urdfdom keeps none), and the checks of the robot's structure that urdfdom would only
// log: every joint of a known type between two known links, each link the child of at most one
// joint, one root, no cycle, unique names. The elements kinviz does not read (collision,
// transmission, gazebo, safety_controller, dynamics, calibration, texture, sensors) are listed
// once each as notes. Errors are SceneError "file:line:1: ..." at the element concerned.

#include <map>
#include <string>
#include <vector>

namespace kinviz {

/// One <joint> as written: its name, type, the links it joins and its line.
struct UrdfXmlJoint {
  std::string name, type, parent, child;
  int line = 1;
  int origin_line = 0, axis_line = 0, limit_line = 0, mimic_line = 0;
};

/// One <link>: its name, its line and those of its <inertial> and <visual> elements.
struct UrdfXmlLink {
  std::string name;
  int line = 1;
  int inertial_line = 0;
  std::vector<int> visual_lines;
};

/// The structure of a URDF file with its line numbers.
struct UrdfXml {
  std::string robot_name;
  std::vector<UrdfXmlLink> links;    ///< in file order
  std::vector<UrdfXmlJoint> joints;  ///< in file order
  std::string root;                  ///< the root link
  /// "file:line: note: ..." for each kind of element kinviz does not read, at its first use.
  std::vector<std::string> notes;
  const UrdfXmlLink& link(const std::string& name) const;
  const UrdfXmlJoint& joint(const std::string& name) const;
  std::map<std::string, std::size_t> link_index, joint_index;
};

/// The joint types of URDF, as written.
inline constexpr const char* kUrdfJointTypes[] = {"revolute", "continuous", "prismatic",
                                                  "fixed",    "floating",   "planar"};

/// Reads the XML text of the URDF file `source` and checks its structure. Throws SceneError.
UrdfXml readUrdfXml(const std::string& text, const std::string& source);

}  // namespace kinviz
