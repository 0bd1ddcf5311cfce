// YAML text -> SceneDescription: the top-level keys checked, then each key family read in turn
// (scene_description.hpp lists them). Every error names file:line:col (1-based) of the
// offending node; the first error found is the one reported, so the order below is part of the
// messages.
#include "kinematics/scene/scene_yaml.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_panels.hpp"
#include "kinematics/scene/scene_quadrotor.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

namespace {

SceneDescription readScene(const YAML::Node& root, const YamlReader& r) {
  if (!root.IsMap())
    r.fail(root, "a scene file must be a mapping with frames, points, bodies, ...");
  r.checkKeys(root,
              {"name", "title", "description", kParametersKey, kTimeKey, kFramesKey, kPointsKey,
               kVectorsKey, kBodiesKey, kLoopsKey, kShowKey, kCameraKey, kSceneDynamicsKey,
               kSimulationKey, kAnnotationsKey, kPanelsKey, kStylesKey, kQuadrotorsKey, kLabelsKey},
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
  return scene;
}

}  // namespace

SceneDescription readSceneYaml(const std::string& yaml, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::DeepRecursion& e) {  // parse_scene's own limit normally comes first
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1,
                     "lists and mappings nested too deeply (see docs/limits.md)");
  } catch (const YAML::ParserException& e) {
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
  }
  try {
    return readScene(root, YamlReader(source));
  } catch (const YAML::BadConversion& e) {
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1,
                     "a value of the wrong kind here (a list or mapping where a single value was "
                     "expected, or the other way round)");
  } catch (const YAML::Exception& e) {
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
}

}  // namespace kinviz
