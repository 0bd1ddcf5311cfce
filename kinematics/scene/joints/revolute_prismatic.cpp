#include "kinematics/scene/joints/revolute_prismatic.hpp"

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/scene_dynamics.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

void readRevolutePrismaticJoint(const YAML::Node& j, const std::string& what, JointDescription& d,
                                const YamlReader& r) {
  r.checkKeys(j, {"type", "axis", "coordinate", "motion", kJointDynamicsKey}, what);
  readJointDamping(j, d, r);
  d.axis = r.optionalAxis(j["axis"], what + " axis");
  d.coordinate = r.optionalName(j["coordinate"], what + " coordinate");
  d.motion = readMotion(j["motion"], what + " motion", r);
}

void buildRevolutePrismaticJoint(const JointDescription& j, const Frame& frame,
                                 const std::string& what, JointNodes& nodes, BuildContext& b) {
  const bool revolute = j.type == JointType::Revolute;
  const AxisJoint kind = revolute ? AxisJoint::Revolute : AxisJoint::Prismatic;
  const char* default_coordinate = revolute ? "angle" : "position";
  const Eigen::Vector3d axis =
      j.axis ? b.axisOrVector(*j.axis, what + " axis") : Eigen::Vector3d::UnitZ();
  const std::string cname =
      j.coordinate ? j.coordinate->text : frame.name + "." + default_coordinate;
  const int c = addCoordinate(cname, j.motion, j.at, what + " motion", b);
  nodes.chain.push_back(makeNode(frame.name, -1, kind, axis, c));
}

}  // namespace kinviz
