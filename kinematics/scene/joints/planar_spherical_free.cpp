#include "kinematics/scene/joints/planar_spherical_free.hpp"

#include <array>

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/yaml_reader.hpp"
#include "kinematics/spatial/rotation.hpp"

namespace kinviz {

namespace {

// `coordinates`: the names of the joint's n coordinates.
void readCoordinateNames(const YAML::Node& j, const std::string& what, std::size_t n,
                         JointDescription& d, const YamlReader& r) {
  if (const YAML::Node cn = j["coordinates"]) {
    if (!cn.IsSequence() || cn.size() != n)
      r.fail(cn, what + " coordinates must be a list of " + std::to_string(n) + " names");
    std::vector<SourceText> names;
    for (std::size_t i = 0; i < n; ++i) names.push_back(r.name(cn[i], what + " coordinate name"));
    d.coordinates = names;
  }
}

// `motion`: one motion per coordinate, each named in messages by its entry of `whats`.
void readMotionList(const YAML::Node& j, const std::string& what,
                    const std::vector<std::string>& whats, JointDescription& d,
                    const YamlReader& r) {
  const std::size_t n = whats.size();
  d.motions.assign(n, MotionDescription{});
  const YAML::Node mo = j["motion"];
  if (!mo) return;
  if (!mo.IsSequence() || mo.size() != n)
    r.fail(mo, what + " motion must be a list of " + std::to_string(n) + " motions");
  for (std::size_t i = 0; i < n; ++i) d.motions[i] = readMotion(mo[i], whats[i], r);
}

}  // namespace

void readPlanarSphericalFreeJoint(const YAML::Node& j, const std::string& what, JointDescription& d,
                                  const YamlReader& r) {
  if (d.type == JointType::Planar) {
    r.checkKeys(j, {"type", "coordinates", "motion"}, what);
    readCoordinateNames(j, what, 3, d, r);
    readMotionList(j, what, {what + " motion x", what + " motion y", what + " motion theta"}, d, r);
    return;
  }
  r.checkKeys(j, {"type", "sequence", "coordinates", "motion", "intermediate_frames"}, what);
  if (const YAML::Node s = j["sequence"]) {
    const auto parsed = EulerSequence::parse(r.text(s, what + " sequence"));
    if (!parsed)
      r.fail(s, what + " sequence '" + s.Scalar() +
                    "' is not an Euler sequence; expected e.g. zxz, zyx, 'extrinsic xyz'");
    d.sequence = *parsed;
  }
  const std::size_t n = d.type == JointType::Free ? 6 : 3;
  readCoordinateNames(j, what, n, d, r);
  readMotionList(j, what, std::vector<std::string>(n, what + " motion"), d, r);
  if (j["intermediate_frames"])
    d.intermediate_frames = r.boolean(j["intermediate_frames"], what + " intermediate_frames");
}

void buildPlanarSphericalFreeJoint(const JointDescription& j, const Frame& frame,
                                   const std::string& what, JointNodes& nodes, BuildContext& b) {
  std::vector<Node>& chain = nodes.chain;
  const auto coordinateNames = [&](std::vector<std::string> defaults) {
    if (j.coordinates) {
      for (std::size_t i = 0; i < defaults.size(); ++i) defaults[i] = (*j.coordinates)[i].text;
    } else {
      for (auto& d : defaults) d = frame.name + "." + d;
    }
    return defaults;
  };
  if (j.type == JointType::Planar) {
    const auto names = coordinateNames({"x", "y", "theta"});
    const auto& mo = j.motions;
    chain.push_back(makeNode(frame.name + ".x", -1, AxisJoint::Prismatic, Eigen::Vector3d::UnitX(),
                             addCoordinate(names[0], mo[0], j.at, what + " motion x", b)));
    chain.push_back(makeNode(frame.name + ".y", -1, AxisJoint::Prismatic, Eigen::Vector3d::UnitY(),
                             addCoordinate(names[1], mo[1], j.at, what + " motion y", b)));
    chain.push_back(makeNode(frame.name, -1, AxisJoint::Revolute, Eigen::Vector3d::UnitZ(),
                             addCoordinate(names[2], mo[2], j.at, what + " motion theta", b)));
    return;
  }
  const EulerSequence seq = j.sequence;
  const bool is_free = j.type == JointType::Free;
  std::vector<std::string> defaults;
  if (is_free) defaults = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) defaults.push_back(std::string("q") + char('1' + i));
  const auto names = coordinateNames(defaults);
  const auto& mo = j.motions;
  std::size_t k = 0;
  if (is_free) {
    for (; k < 3; ++k)
      chain.push_back(makeNode(frame.name + "." + "xyz"[k], -1, AxisJoint::Prismatic,
                               Eigen::Vector3d::Unit(Eigen::Index(k)),
                               addCoordinate(names[k], mo[k], j.at, what + " motion", b)));
  }
  // Intrinsic a-b-c: rotate about a, then the new b, then c. Extrinsic a-b-c with angles
  // (q1, q2, q3) equals intrinsic c-b-a with (q3, q2, q1).
  std::array<int, 3> order{0, 1, 2};
  if (!seq.intrinsic) order = {2, 1, 0};
  std::array<int, 3> coords{};
  for (int i = 0; i < 3; ++i)
    coords[i] = addCoordinate(names[k + i], mo[k + i], j.at, what + " motion", b);
  nodes.rotations_from = chain.size();
  for (int i = 0; i < 3; ++i) {
    const int a = order[i];
    const std::string nname = i == 2 ? frame.name : frame.name + std::string(i + 1, '\'');
    Node n = makeNode(nname, -1, AxisJoint::Revolute, axisVector(seq.axes[a]), coords[a]);
    // Intrinsic: the nodes after the first and second rotation are the intermediate frames.
    n.is_frame = j.intermediate_frames && seq.intrinsic && i < 2;
    chain.push_back(n);
  }
  if (j.intermediate_frames && !seq.intrinsic) {
    // Extrinsic: after the first rotation R_a(q1), after the second R_b(q2) R_a(q1), both
    // about the parent's fixed axes: side branches, not on the chain to the final frame.
    std::vector<Node>& side = nodes.side;
    const std::string once = frame.name + "'", twice = frame.name + "''";
    side.push_back(makeNode(once, -1, AxisJoint::Revolute, axisVector(seq.axes[0]), coords[0]));
    side.back().is_frame = true;
    side.push_back(
        makeNode(twice + ".b", -1, AxisJoint::Revolute, axisVector(seq.axes[1]), coords[1]));
    side.push_back(makeNode(twice, -2, AxisJoint::Revolute, axisVector(seq.axes[0]), coords[0]));
    side.back().is_frame = true;
  }
}

std::vector<std::string> intermediateFrameNames(const std::string& frame_name,
                                                const JointDescription& j) {
  if ((j.type != JointType::Spherical && j.type != JointType::Free) || !j.intermediate_frames)
    return {};
  return {frame_name + "'", frame_name + "''"};
}

}  // namespace kinviz
