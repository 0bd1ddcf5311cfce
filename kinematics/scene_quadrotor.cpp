#include "kinematics/scene_quadrotor.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "kinematics/did_you_mean.hpp"
#include "kinematics/yaml_location.hpp"

namespace kinviz {

namespace {

[[noreturn]] void fail(const std::string& source, const SourceLocation& at,
                       const std::string& message) {
  failAt(source, at, message);
}

// The scalar keys, the 3-vectors and the nested mappings of a quadrotor.
const std::set<std::string> kScalars = {"frame",
                                        "mass",
                                        "arm",
                                        "drag",
                                        "start.yaw",
                                        "control.yaw",
                                        "control.damping",
                                        "control.frequency.position",
                                        "control.frequency.attitude",
                                        "control.flip.start",
                                        "control.flip.duration",
                                        "control.flip.thrust"};
const std::set<std::string> kVectors = {"inertia", "start.position", "start.velocity",
                                        "control.position"};
const std::set<std::string> kMaps = {"start", "control", "control.frequency", "control.flip"};

void flatten(const std::string& source, const YAML::Node& node, const std::string& prefix,
             std::map<std::string, SourceText>& out) {
  std::vector<std::string> keys;
  for (const std::string& k : kScalars)
    if (k.rfind(prefix, 0) == 0 && k.find('.', prefix.size()) == std::string::npos)
      keys.push_back(k.substr(prefix.size()));
  for (const auto* set : {&kVectors, &kMaps})
    for (const std::string& k : *set)
      if (k.rfind(prefix, 0) == 0 && k.find('.', prefix.size()) == std::string::npos)
        keys.push_back(k.substr(prefix.size()));
  std::sort(keys.begin(), keys.end());
  const std::string where =
      prefix.empty() ? "a quadrotor" : "quadrotor " + prefix.substr(0, prefix.size() - 1);
  if (!node.IsMap()) fail(source, yamlLocation(node), where + " must be a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string path = prefix + key;
    if (!std::count(keys.begin(), keys.end(), key)) {
      std::string list;
      for (const std::string& k : keys) list += (list.empty() ? "" : ", ") + k;
      fail(source, yamlLocation(kv.first),
           "unknown key '" + key + "' in " + where + didYouMean(key, keys) +
               "; expected one of: " + list);
    }
    const YAML::Node v = kv.second;
    if (kMaps.count(path)) {
      flatten(source, v, path + ".", out);
    } else if (kVectors.count(path)) {
      if (!v.IsSequence() || v.size() != 3)
        fail(source, yamlLocation(v), "quadrotor " + path + " must be a list of 3 values");
      for (std::size_t i = 0; i < 3; ++i) {
        if (!v[i].IsScalar())
          fail(source, yamlLocation(v[i]), "quadrotor " + path + " must be a list of 3 values");
        out[path + "." + std::to_string(i + 1)] = {v[i].Scalar(), yamlLocation(v[i]),
                                                   v[i].Tag() == "!"};
      }
    } else {
      if (!v.IsScalar())
        fail(source, yamlLocation(v), "quadrotor " + path + " must be a number or an expression");
      out[path] = {v.Scalar(), yamlLocation(v), v.Tag() == "!"};
    }
  }
}

}  // namespace

void readQuadrotors(const YAML::Node& root, SceneDescription& d, const std::string& source) {
  const YAML::Node list = root[kQuadrotorsKey];
  if (!list) return;
  if (!list.IsSequence())
    fail(source, yamlLocation(list), "quadrotors must be a list of mappings {frame, mass, ...}");
  for (const YAML::Node& q : list) {
    std::map<std::string, SourceText> keys;
    keys[""] = {"", yamlLocation(q), false};
    flatten(source, q, "", keys);
    if (!keys.count("frame"))
      fail(source, yamlLocation(q),
           "a quadrotor needs the key 'frame' (a frame with a free joint)");
    d.quadrotors.push_back(keys);
  }
}

void buildQuadrotors(const SceneDescription& d, Scene& scene, const QuadrotorNumber& number,
                     const QuadrotorExpression& expression) {
  Model& m = scene.model;
  for (const auto& keys : d.quadrotors) {
    const auto has = [&](const std::string& k) { return keys.count(k) > 0; };
    const auto num = [&](const std::string& k, double fallback) {
      return has(k) ? number(keys.at(k), "quadrotor " + k) : fallback;
    };
    const auto positive = [&](const std::string& k, double fallback) {
      const double v = num(k, fallback);
      if (!(v > 0.0) || !std::isfinite(v)) {
        std::ostringstream os;
        os << "quadrotor " << k << " " << v << " must be positive";
        fail(d.source, keys.at(k).at, os.str());
      }
      return v;
    };
    const auto vec = [&](const std::string& k, const Eigen::Vector3d& fallback) {
      Eigen::Vector3d v = fallback;
      for (int i = 0; i < 3; ++i) {
        const std::string c = k + "." + std::to_string(i + 1);
        if (has(c)) v(i) = number(keys.at(c), "quadrotor " + k);
      }
      return v;
    };
    QuadrotorSpec q;
    const SourceText& frame = keys.at("frame");
    q.frame_name = frame.text;
    q.line = keys.at("").at.line;
    q.column = keys.at("").at.column;
    q.frame = m.frameIndex(frame.text);
    const auto desc =
        std::find_if(d.frames.begin(), d.frames.end(),
                     [&](const FrameDescription& f) { return f.name.text == frame.text; });
    if (q.frame < 0 || desc == d.frames.end() || desc->joint.type != JointType::Free)
      fail(d.source, frame.at,
           "quadrotor frame '" + frame.text + "' must be a frame of the scene with a free joint");
    q.sequence = desc->joint.sequence.name();
    // The free joint's nodes from the frame up: the three rotations, then z, y, x.
    int node = m.frames[std::size_t(q.frame)].node;
    std::array<int, 6> chain{};
    for (int k = 5; k >= 0; --k) {
      chain[std::size_t(k)] = m.nodes[std::size_t(node)].coordinate;
      node = m.nodes[std::size_t(node)].parent;
    }
    for (int k = 0; k < 3; ++k) q.coordinates[std::size_t(k)] = chain[std::size_t(k)];
    for (int k = 0; k < 3; ++k)  // angle k on rotation node k (intrinsic) or 2 - k (extrinsic)
      q.coordinates[std::size_t(3 + k)] =
          chain[std::size_t(3 + (desc->joint.sequence.intrinsic ? k : 2 - k))];
    for (const int c : q.coordinates) m.coordinates[std::size_t(c)].kind = MotionKind::Flown;

    QuadrotorBody& b = q.body;
    b.mass = positive("mass", b.mass);
    const Eigen::Vector3d I = vec("inertia", b.inertia.diagonal());
    if (!(I.minCoeff() > 0.0) || I(0) + I(1) < I(2) || I(1) + I(2) < I(0) || I(0) + I(2) < I(1))
      fail(d.source, has("inertia.1") ? keys.at("inertia.1").at : keys.at("").at,
           "quadrotor inertia must be three positive principal moments satisfying the triangle "
           "inequality");
    b.inertia = I.asDiagonal();
    b.arm = positive("arm", b.arm);
    b.drag = positive("drag", b.drag);
    b.gravity = m.gravity;
    q.initial.position = vec("start.position", Eigen::Vector3d::Zero());
    q.initial.velocity = vec("start.velocity", Eigen::Vector3d::Zero());
    q.initial.attitude = Eigen::AngleAxisd(num("start.yaw", 0.0), Eigen::Vector3d::UnitZ());

    QuadrotorController& c = q.control;
    for (int i = 0; i < 3; ++i) {
      const std::string k = "control.position." + std::to_string(i + 1);
      c.position[std::size_t(i)] = has(k)
                                       ? expression(keys.at(k), "quadrotor control position")
                                       : Expression::parse(std::to_string(q.initial.position(i)));
    }
    if (has("control.yaw")) c.yaw = expression(keys.at("control.yaw"), "quadrotor control yaw");
    c.position_frequency = positive("control.frequency.position", c.position_frequency);
    c.attitude_frequency = positive("control.frequency.attitude", c.attitude_frequency);
    c.damping = positive("control.damping", c.damping);
    if (has("control.flip.start")) c.flip_start = num("control.flip.start", 0.0);
    c.flip_duration = positive("control.flip.duration", c.flip_duration);
    c.flip_thrust = num("control.flip.thrust", c.flip_thrust);
    m.quadrotors.push_back(q);
  }
}

}  // namespace kinviz
