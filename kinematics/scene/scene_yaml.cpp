// YAML text -> SceneDescription: the top-level keys checked, then each key family read in turn
// (scene_description.hpp lists them). Every error names file:line:col (1-based) of the
// offending node; the first error found is the one reported, so the order below is part of the
// messages.
#include "kinematics/scene/scene_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_panels.hpp"
#include "kinematics/scene/scene_quadrotor.hpp"
#include "kinematics/scene/urdf/urdf_scene.hpp"
#include "kinematics/scene/yaml_reader.hpp"
#include "kinematics/scene/yaml_strict.hpp"

namespace kinviz {

namespace {

SceneDescription readScene(const YAML::Node& root, const YamlReader& r, const SceneFiles& files) {
  if (!root.IsMap())
    r.fail(root, "a scene file must be a mapping with frames, points, bodies, ...");
  r.checkKeys(root, {"name",     "title",    "description",     kParametersKey, kTimeKey,
                     kFramesKey, kPointsKey, kVectorsKey,       kBodiesKey,     kLoopsKey,
                     kShowKey,   kCameraKey, kSceneDynamicsKey, kSimulationKey, kAnnotationsKey,
                     kPanelsKey, kStylesKey, kQuadrotorsKey,    kLabelsKey,     kGraphicalKey,
                     kRobotKey},
              "the scene");
  SceneDescription scene;
  scene.source = r.source();
  if (root["name"]) scene.name = r.text(root["name"], "name");
  if (root["title"]) scene.title = r.text(root["title"], "title", kMaxTextLength);
  if (root["description"])
    scene.description = r.text(root["description"], "description", kMaxTextLength);
  readParameters(root, scene.parameters, r);
  readTime(root, scene.time, r);
  readFrames(root, scene.frames, r);
  readPoints(root, scene.points, r);
  readVectors(root, scene.vectors, r);
  readBodies(root, scene.bodies, r);
  // The robot's frames and bodies go first (they are the scene's own frames' parents).
  const std::string folder =
      files.folder ? *files.folder : std::filesystem::path(r.source()).parent_path().string();
  readRobot(root, scene, folder, UrdfOptions{files.package_paths}, r);
  readLoops(root, scene, r);
  readShow(root, scene.show, r);
  readCamera(root, scene.camera, r);
  readGravity(root, scene, r);
  readSimulation(root, scene, r);
  readQuadrotors(root, scene, r);
  readAnnotations(root, scene.annotations, r);
  readScenePanels(root, scene, r);
  readStyles(root, scene.styles, r);
  readLabels(root, scene.labels, r);
  readGraphical(root, scene.graphical, r);
  applyRobotDefaults(root, scene);
  return scene;
}

}  // namespace

SceneDescription readSceneYaml(const std::string& yaml, const std::string& source,
                               const SceneFiles& files) {
  const YAML::Node root = loadStrictYaml(yaml, source);
  try {
    return readScene(root, YamlReader(source), files);
  } catch (const YAML::BadConversion& e) {
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1,
                     "a value of the wrong kind here (a list or mapping where a single value was "
                     "expected, or the other way round)");
  } catch (const YAML::Exception& e) {
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
}

}  // namespace kinviz
