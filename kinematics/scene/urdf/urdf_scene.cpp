#include "kinematics/scene/urdf/urdf_scene.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/scene_dynamics.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

namespace {

SourceText text(const std::string& s, const SourceLocation& at) {
  return {s, at, false};
}

// URDF's convention: z up, gravity along -z; the links' frames shown, seen in perspective.
void robotDefaults(SceneDescription& d, bool gravity_given) {
  if (!gravity_given) {
    SourceVector g;
    g.at = d.robot_at;
    for (const char* c : {"0", "0", "-9.81"}) g.components.push_back(text(c, d.robot_at));
    d.gravity = g;
  }
  if (!d.show.present) {
    d.show.present = true;
    d.show.frames = NameList{true, {}};
  }
  if (!d.show.planar) d.show.planar = false;
}

// The coordinate `name` of the robot's frames: its joint and, for planar and free joints, which
// of its coordinates; nullptr when no joint has it.
MotionDescription* motionOf(std::vector<FrameDescription>& frames, std::size_t count,
                            const std::string& name, FrameDescription** frame) {
  for (std::size_t k = 0; k < count; ++k) {
    JointDescription& j = frames[k].joint;
    *frame = &frames[k];
    if (j.coordinate && j.coordinate->text == name) return &j.motion;
    if (j.coordinates)
      for (std::size_t i = 0; i < j.coordinates->size(); ++i)
        if ((*j.coordinates)[i].text == name) return &j.motions[i];
  }
  return nullptr;
}

}  // namespace

bool isUrdfPath(const std::string& path) {
  if (path.size() < 5) return false;
  std::string ext = path.substr(path.size() - 5);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".urdf";
}

SceneDescription urdfSceneDescription(const std::string& path, const std::string& source,
                                      const UrdfOptions& options) {
  auto robot = std::make_shared<UrdfRobot>(readUrdf(path, source, options));
  SceneDescription d;
  d.source = source;
  d.name = std::filesystem::path(path).stem().string();
  if (!robot->name.empty()) d.title = robot->name;
  d.frames = robot->frames;
  d.bodies = robot->bodies;
  d.robot = robot;
  robotDefaults(d, false);
  return d;
}

void readRobot(const YAML::Node& root, SceneDescription& scene, const std::string& folder,
               const UrdfOptions& options, const YamlReader& r) {
  const YAML::Node node = root[kRobotKey];
  if (!node) return;
  if (!node.IsMap()) r.fail(node, "robot must be a mapping {urdf: FILE, motion: {...}}");
  r.checkKeys(node, {"urdf", "parent", "motion"}, "robot");
  const YAML::Node file = r.require(node, "urdf", "robot");
  const std::string written = r.text(file, "robot urdf");
  std::filesystem::path p(written);
  if (p.is_relative()) p = std::filesystem::path(folder) / p;
  const std::string path = p.lexically_normal().string();
  if (!std::filesystem::is_regular_file(p))
    r.fail(file, "the URDF file '" + written + "' is not found (looked for " + path +
                     ", relative to the scene file's folder)");
  auto robot = std::make_shared<UrdfRobot>(readUrdf(path, path, options));
  scene.robot_at = yamlLocation(node);
  std::vector<FrameDescription> frames = robot->frames;
  const std::size_t count = frames.size();
  // The root link on a frame of the scene (a mobile base, say) instead of on I.
  if (const auto parent = r.optionalName(node["parent"], "robot parent"))
    frames.front().parent = *parent;
  if (const YAML::Node motions = node["motion"]) {
    if (!motions.IsMap())
      r.fail(motions, "robot motion must be a mapping of joint names to motions");
    std::set<std::string> given;
    for (const auto& kv : motions) {
      const std::string name = r.keyName(kv.first, "robot motion");
      FrameDescription* frame = nullptr;
      MotionDescription* m = motionOf(frames, count, name, &frame);
      if (!m)
        r.fail(kv.first, "'" + name + "' is not a moving joint of the robot in " + written +
                             didYouMean(name, robot->joints) +
                             "; expected a revolute, continuous, prismatic, planar or floating "
                             "joint's name");
      if (m->kind == MotionDescription::Kind::Follow)
        r.fail(kv.first, "joint '" + name + "' mimics joint '" + m->follow.text + "' (" + path +
                             ":" + std::to_string(m->at.line) + "); give '" + m->follow.text +
                             "' the motion instead");
      *m = readMotion(kv.second, "motion of joint '" + name + "'", r);
    }
  }
  scene.frames.insert(scene.frames.begin(), frames.begin(), frames.end());
  scene.bodies.insert(scene.bodies.begin(), robot->bodies.begin(), robot->bodies.end());
  scene.robot = robot;
}

void applyRobotDefaults(const YAML::Node& root, SceneDescription& scene) {
  if (scene.robot) robotDefaults(scene, bool(root[kSceneDynamicsKey]));
}

void buildRobot(const SceneDescription& d, BuildContext& b) {
  if (!d.robot) return;
  for (const std::string& note : d.robot->notes) b.scene.notes.push_back(note);
}

}  // namespace kinviz
