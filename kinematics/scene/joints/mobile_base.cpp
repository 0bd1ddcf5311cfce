#include "kinematics/scene/joints/mobile_base.hpp"

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

void readMobileBaseJoint(const YAML::Node& j, const std::string& what, JointDescription& d,
                         const YamlReader& r) {
  switch (d.type) {
    case JointType::DiffDrive:
      r.checkKeys(j, {"type", "wheel_radius", "track", "left", "right", "initial"}, what);
      d.track = r.scalar(r.require(j, "track", what), what + " track");
      d.input_a = r.scalar(r.require(j, "left", what), what + " left wheel speed");
      d.input_b = r.scalar(r.require(j, "right", what), what + " right wheel speed");
      d.wheel_radius = r.scalar(r.require(j, "wheel_radius", what), what + " wheel_radius");
      d.initial = r.optionalVec3(j["initial"], what + " initial [x, y, theta]");
      break;
    case JointType::Ackermann:
      r.checkKeys(j, {"type", "wheel_radius", "wheelbase", "track", "speed", "steering", "initial"},
                  what);
      d.track = r.scalar(r.require(j, "track", what), what + " track");
      [[fallthrough]];
    case JointType::Bicycle:
      if (d.type == JointType::Bicycle)
        r.checkKeys(j, {"type", "wheel_radius", "wheelbase", "speed", "steering", "initial"}, what);
      d.wheelbase = r.scalar(r.require(j, "wheelbase", what), what + " wheelbase");
      d.input_a = r.scalar(r.require(j, "speed", what), what + " speed");
      d.input_b = r.scalar(r.require(j, "steering", what), what + " steering");
      d.wheel_radius = r.scalar(r.require(j, "wheel_radius", what), what + " wheel_radius");
      d.initial = r.optionalVec3(j["initial"], what + " initial [x, y, theta]");
      break;
    default:
      break;
  }
}

void buildMobileBaseJoint(const JointDescription& j, const Frame& frame, const std::string& what,
                          JointNodes& nodes, BuildContext& b) {
  Model& m = b.scene.model;
  MobileBase base;
  base.name = frame.name;
  const bool diff = j.type == JointType::DiffDrive;
  base.kind = diff                           ? MobileBase::Kind::DiffDrive
              : j.type == JointType::Bicycle ? MobileBase::Kind::Bicycle
                                             : MobileBase::Kind::Ackermann;
  if (j.type == JointType::Ackermann) base.track = b.positive(j.track, what + " track");
  // An input is replaced by --set BASE.left=... (BASE.right, BASE.speed, BASE.steering) like a
  // parameter: the override's text is compiled in its place.
  const auto input = [&](const SourceText& text, const char* key, const std::string& name) {
    const std::string full = frame.name + "." + key;
    if (const Override* over = b.findOverride(full)) {
      b.used_overrides.insert(full);
      try {
        return b.expression(SourceText{over->value, {1, 1}, false}, "--set " + full);
      } catch (const SceneError& e) {
        throw BuildContext::overrideError(full, e);
      }
    }
    return b.expression(text, what + " " + name);
  };
  if (diff) {
    base.track = b.positive(j.track, what + " track");
    base.input_a = input(j.input_a, "left", "left wheel speed");
    base.input_b = input(j.input_b, "right", "right wheel speed");
  } else {
    base.wheelbase = b.positive(j.wheelbase, what + " wheelbase");
    base.input_a = input(j.input_a, "speed", "speed");
    base.input_b = input(j.input_b, "steering", "steering");
  }
  base.wheel_radius = b.positive(j.wheel_radius, what + " wheel_radius");
  if (j.initial) base.initial = b.vec3(*j.initial, what + " initial [x, y, theta]");
  m.bases.push_back(base);
  b.base_at.push_back(j.at);
  const int index = int(m.bases.size()) - 1;
  const char* names[3] = {"x", "y", "theta"};
  for (int i = 0; i < 3; ++i) {
    Coordinate c;
    c.name = frame.name + "." + names[i];
    c.kind = MotionKind::Linked;
    c.link.base = index;
    c.link.signal = i;
    b.coordinate_names.insert(c.name);
    m.coordinates.push_back(c);
    b.coordinate_at.push_back(j.at);
    nodes.chain.push_back(makeNode(i == 2 ? frame.name : frame.name + "." + names[i], -1,
                                   i == 2 ? AxisJoint::Revolute : AxisJoint::Prismatic,
                                   Eigen::Vector3d::Unit(i), int(m.coordinates.size()) - 1));
  }
}

}  // namespace kinviz
