#include "kinematics/scene/scene_dynamics_yaml.hpp"

#include <algorithm>
#include <vector>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/yaml_location.hpp"

namespace kinviz {

namespace {

[[noreturn]] void fail(const std::string& source, const YAML::Node& node,
                       const std::string& message) {
  failAt(source, node, message);
}

SourceText scalar(const std::string& source, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) fail(source, node, what + " must be a number or an expression");
  return {node.Scalar(), yamlLocation(node), node.Tag() == "!"};
}

SourceVector vec3(const std::string& source, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 3)
    fail(source, node, what + " must be a list of 3 numbers [x, y, z]");
  SourceVector v;
  v.at = yamlLocation(node);
  for (std::size_t i = 0; i < 3; ++i)
    v.components.push_back(scalar(source, node[i], what + " component " + std::to_string(i + 1)));
  return v;
}

}  // namespace

void readFrameInertia(const YAML::Node& frame, FrameDescription& d, const std::string& source) {
  const YAML::Node node = frame[kFrameDynamicsKey];
  if (!node) return;
  const std::string what = "inertia of frame '" + d.name.text + "'";
  if (!node.IsMap()) fail(source, node, what + " must be a mapping {mass, com, tensor}");
  const std::vector<std::string> keys = {"mass", "com", "tensor"};
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      fail(source, kv.first,
           "unknown key '" + key + "' in " + what + didYouMean(key, keys) +
               "; expected one of: mass, com, tensor");
  }
  InertiaDescription in;
  in.at = yamlLocation(node);
  if (!node["mass"]) fail(source, node, what + " needs the key 'mass'");
  in.mass = scalar(source, node["mass"], what + " mass");
  if (node["com"]) in.com = vec3(source, node["com"], what + " centre of mass");
  if (const YAML::Node t = node["tensor"]) {
    in.tensor_at = yamlLocation(t);
    const std::string tw = what + " tensor";
    const bool rows = t.IsSequence() && t.size() == 3 && t[0].IsSequence();
    if (rows) {
      for (std::size_t r = 0; r < 3; ++r) {
        if (!t[r].IsSequence() || t[r].size() != 3)
          fail(source, t[r], tw + " row " + std::to_string(r + 1) + " must be 3 numbers");
        for (std::size_t c = 0; c < 3; ++c)
          in.tensor.push_back(scalar(source, t[r][c], tw + " entry"));
      }
    } else if (t.IsSequence() && (t.size() == 3 || t.size() == 6)) {
      for (std::size_t i = 0; i < t.size(); ++i) in.tensor.push_back(scalar(source, t[i], tw));
    } else {
      fail(source, t,
           tw + " must be [Ixx, Iyy, Izz], [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] or three rows of 3");
    }
  }
  d.inertia = in;
}

void readBodyMass(const YAML::Node& body, BodyDescription& d, const std::string& source) {
  if (body["mass"] && body["density"])
    fail(source, body["density"], "a body has a mass or a density, not both");
  if (body["mass"]) d.mass = scalar(source, body["mass"], "body mass");
  if (body["density"]) d.density = scalar(source, body["density"], "body density");
}

void readJointDamping(const YAML::Node& joint, JointDescription& d, const std::string& source) {
  if (const YAML::Node n = joint[kJointDynamicsKey]) d.damping = scalar(source, n, "joint damping");
}

void readGravity(const YAML::Node& root, SceneDescription& d, const std::string& source) {
  if (const YAML::Node n = root[kSceneDynamicsKey]) d.gravity = vec3(source, n, "gravity");
}

void readSimulatedMotion(const YAML::Node& motion, MotionDescription& m,
                         const std::string& source) {
  m.kind = MotionDescription::Kind::Simulate;
  m.expression = scalar(source, motion["simulate"], "simulated motion initial value");
  if (motion["rate"]) m.rate = scalar(source, motion["rate"], "simulated motion rate");
  if (motion["force"]) m.force = scalar(source, motion["force"], "simulated motion force");
}

namespace {

NameList names(const std::string& source, const YAML::Node& node, const std::string& what,
               const char* kind) {
  NameList out;
  if (node.IsScalar() && node.Scalar() == "all") {
    out.all = true;
    return out;
  }
  if (!node.IsSequence())
    fail(source, node, what + " must be a list of " + std::string(kind) + " names (or 'all')");
  for (const auto& n : node) {
    if (!n.IsScalar()) fail(source, n, what + " entries must be " + std::string(kind) + " names");
    out.names.push_back({n.Scalar(), yamlLocation(n), false});
  }
  return out;
}

}  // namespace

void readShowDynamics(const YAML::Node& show, ShowDescription& d, const std::string& source) {
  ShowDynamicsDescription& s = d.dynamics;
  if (const YAML::Node n = show["torques"])
    s.torques = names(source, n, "show torques", "coordinate");
  if (const YAML::Node n = show["gravity_forces"])
    s.gravity_forces = names(source, n, "show gravity_forces", "frame");
  if (const YAML::Node n = show["centre_of_mass"]) {
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    if (v == "true" || v == "yes" || v == "on")
      s.centre_of_mass = true;
    else if (v == "false" || v == "no" || v == "off")
      s.centre_of_mass = false;
    else
      fail(source, n, "show centre_of_mass must be true or false (got '" + v + "')");
  }
  if (const YAML::Node n = show["constraint_reactions"]) {
    s.constraint_reactions_at = yamlLocation(n);
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    if (v == "true" || v == "yes" || v == "on")
      s.constraint_reactions = NameList{true, {}};
    else if (v == "false" || v == "no" || v == "off")
      s.constraint_reactions = NameList{};
    else if (n.IsSequence())
      s.constraint_reactions = names(source, n, "show constraint_reactions", "frame");
    else
      fail(source, n,
           "show constraint_reactions must be true, false or a list of the frames the loops "
           "close on (got '" +
               v + "')");
  }
  if (const YAML::Node n = show["torque_scale"])
    s.torque_scale = scalar(source, n, "show torque_scale");
  if (const YAML::Node n = show["force_scale"])
    s.force_scale = scalar(source, n, "show force_scale");
}

void readSimulation(const YAML::Node& root, SceneDescription& d, const std::string& source) {
  const YAML::Node n = root[kSimulationKey];
  if (!n) return;
  if (!n.IsMap()) fail(source, n, "simulation must be a mapping {integrator, step}");
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    if (key != "integrator" && key != "step")
      fail(source, kv.first,
           "unknown key '" + key + "' in simulation" + didYouMean(key, {"integrator", "step"}) +
               "; expected one of: integrator, step");
  }
  if (n["integrator"]) d.integrator = scalar(source, n["integrator"], "simulation integrator");
  if (n["step"]) d.simulation_step = scalar(source, n["step"], "simulation step");
}

}  // namespace kinviz
