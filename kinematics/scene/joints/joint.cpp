#include "kinematics/scene/joints/joint.hpp"

#include <algorithm>
#include <iterator>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/joints/mobile_base.hpp"
#include "kinematics/scene/joints/planar_spherical_free.hpp"
#include "kinematics/scene/joints/revolute_prismatic.hpp"
#include "kinematics/scene/joints/rolling.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

Node makeNode(const std::string& name, int parent, AxisJoint joint, const Eigen::Vector3d& axis,
              int coordinate) {
  Node n;
  n.name = name;
  n.parent = parent;
  n.joint = joint;
  n.axis = axis;
  n.coordinate = coordinate;
  n.is_frame = false;
  return n;
}

JointDescription readJoint(const YAML::Node& fnode, const std::string& frame_name,
                           const YamlReader& r) {
  JointDescription d;
  d.at = yamlLocation(fnode);
  const YAML::Node j = fnode["joint"];
  if (!j) return d;
  d.at = yamlLocation(j);
  if (j.IsScalar() && j.Scalar() == "fixed") return d;
  if (!j.IsMap()) r.fail(j, "joint of frame '" + frame_name + "' must be a mapping with a type");
  const std::string type = r.text(r.require(j, "type", "joint"), "joint type");
  static const JointType types[] = {
      JointType::Fixed,           JointType::Revolute,  JointType::Prismatic,
      JointType::Planar,          JointType::Spherical, JointType::Free,
      JointType::Rolling,         JointType::DiffDrive, JointType::Bicycle,
      JointType::RollingOnCircle, JointType::Ackermann};
  const auto found = std::find_if(std::begin(types), std::end(types),
                                  [&](JointType t) { return jointTypeName(t) == type; });
  if (found == std::end(types)) {
    std::vector<std::string> names;
    for (const JointType t : types) names.push_back(jointTypeName(t));
    r.fail(j["type"], "unknown joint type '" + type + "'" + didYouMean(type, names) +
                          "; expected one of: fixed, revolute, prismatic, planar, spherical, "
                          "free, rolling, rolling_on_circle, diff_drive, bicycle, ackermann");
  }
  d.type = *found;
  const std::string what = "joint of frame '" + frame_name + "'";
  switch (d.type) {
    case JointType::Fixed:
      r.checkKeys(j, {"type"}, what);
      break;
    case JointType::Revolute:
    case JointType::Prismatic:
      readRevolutePrismaticJoint(j, what, d, r);
      break;
    case JointType::Planar:
    case JointType::Spherical:
    case JointType::Free:
      readPlanarSphericalFreeJoint(j, what, d, r);
      break;
    case JointType::Rolling:
    case JointType::RollingOnCircle:
      readRollingJoint(j, what, d, r);
      break;
    case JointType::DiffDrive:
    case JointType::Bicycle:
    case JointType::Ackermann:
      readMobileBaseJoint(j, what, d, r);
      break;
    case JointType::Intermediate:
      break;
  }
  return d;
}

// Expands the joint of one frame into nodes; the last node carries the frame.
void addJoint(const JointDescription& j, Frame& frame, int parent_node, const Eigen::Matrix3d& R,
              const Eigen::Vector3d& r, BuildContext& b) {
  Model& m = b.scene.model;
  frame.joint_type = j.type;
  const std::string what = "joint of frame '" + frame.name + "'";
  // The placement node (fixed), then the joint's elementary nodes.
  JointNodes nodes;
  Node placement =
      makeNode(frame.name, parent_node, AxisJoint::Fixed, Eigen::Vector3d::UnitZ(), -1);
  placement.R_placement = R;
  placement.r_placement = r;

  switch (j.type) {
    case JointType::Fixed:
    case JointType::Intermediate:
      break;
    case JointType::Revolute:
    case JointType::Prismatic:
      buildRevolutePrismaticJoint(j, frame, what, nodes, b);
      break;
    case JointType::Planar:
    case JointType::Spherical:
    case JointType::Free:
      buildPlanarSphericalFreeJoint(j, frame, what, nodes, b);
      break;
    case JointType::Rolling:
    case JointType::RollingOnCircle:
      buildRollingJoint(j, frame, what, nodes, b);
      break;
    case JointType::DiffDrive:
    case JointType::Bicycle:
    case JointType::Ackermann:
      buildMobileBaseJoint(j, frame, what, nodes, b);
      break;
  }

  // Link the chain: placement first, each next node child of the previous.
  std::vector<Node>& chain = nodes.chain;
  if (chain.empty()) {
    placement.is_frame = true;
    m.nodes.push_back(placement);
  } else {
    placement.name = frame.name + ".placement";
    m.nodes.push_back(placement);
    for (auto& n : chain) {
      n.parent = int(m.nodes.size()) - 1;
      m.nodes.push_back(n);
    }
    m.nodes.back().is_frame = true;
    const std::size_t frame_node = m.nodes.size() - 1;
    const int side_root = int(frame_node - chain.size() + nodes.rotations_from);
    for (auto& n : nodes.side) {
      n.parent = n.parent == -2 ? int(m.nodes.size()) - 1 : side_root;
      m.nodes.push_back(n);
    }
    // Intermediate frames of a spherical joint become frames of the scene too.
    for (std::size_t i = frame_node + 1 - chain.size(); i < m.nodes.size(); ++i) {
      if (i == frame_node) continue;
      if (m.nodes[i].is_frame && m.frameIndex(m.nodes[i].name) < 0) {
        Frame inter;
        inter.name = m.nodes[i].name;
        inter.label = (frame.label.empty() ? frame.name : frame.label) +
                      m.nodes[i].name.substr(frame.name.size());
        inter.node = int(i);
        inter.parent_frame = frame.parent_frame;
        inter.joint_type = JointType::Intermediate;
        m.frames.push_back(inter);
      }
    }
    frame.node = int(frame_node);
    return;
  }
  frame.node = int(m.nodes.size()) - 1;
}

}  // namespace kinviz
