// SceneDescription -> Scene: each key family built in turn (scene_description.hpp lists them),
// then the checks of the whole. Every error names file:line:col (1-based) of the offending text;
// the first error found is the one reported, so the order below is part of the messages.
#include "kinematics/scene/scene_builder.hpp"

#include <string>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/scene_panels.hpp"
#include "kinematics/scene/scene_quadrotor.hpp"
#include "kinematics/scene/urdf/urdf_limits.hpp"
#include "kinematics/scene/urdf/urdf_scene.hpp"
#include "kinematics/scene/velocity_sum_check.hpp"

namespace kinviz {

namespace {

// Every --set must name a parameter or a coordinate with a motion of its own.
void checkOverridesUsed(const BuildContext& b) {
  const Scene& scene = b.scene;
  for (const Override& o : b.overrides) {
    if (!b.used_overrides.count(o.name)) {
      std::vector<std::string> names = b.parameterNames();
      for (const auto& c : scene.model.coordinates) names.push_back(c.name);
      for (const MobileBase& base : scene.model.bases) {
        const bool diff = base.kind == MobileBase::Kind::DiffDrive;
        names.push_back(base.name + (diff ? ".left" : ".speed"));
        names.push_back(base.name + (diff ? ".right" : ".steering"));
      }
      // Coordinates computed from others (a mobile base's x, y, theta, a rolling joint's
      // travel) are listed by check but have no motion of their own to replace.
      if (const int c = scene.model.coordinateIndex(o.name); c >= 0) {
        const Coordinate& coord = scene.model.coordinates[std::size_t(c)];
        std::string from = "is computed from other coordinates";
        if (coord.link.base >= 0)
          from = "is integrated from the inputs of mobile base '" +
                 scene.model.bases[std::size_t(coord.link.base)].name + "'";
        else if (coord.link.coordinate >= 0)
          from = "follows coordinate '" +
                 scene.model.coordinates[std::size_t(coord.link.coordinate)].name + "'";
        throw SceneError("--set", 1, 1,
                         "'" + o.name + "' " + from +
                             " and cannot be set; expected a parameter or a coordinate with "
                             "its own motion");
      }
      throw SceneError("--set", 1, 1,
                       "'" + o.name + "' is neither a parameter nor a coordinate of the scene" +
                           didYouMean(o.name, names));
    }
  }
}

}  // namespace

Scene buildScene(const SceneDescription& d, const std::vector<Override>& overrides) {
  BuildContext b(d, overrides);
  Scene& scene = b.scene;
  scene.source = b.source;
  if (d.name) scene.name = *d.name;
  if (d.title) scene.title = *d.title;
  if (d.description) scene.description = *d.description;
  buildParameters(d.parameters, b);
  buildTime(d.time, b);
  buildFrames(d.frames, b);
  resolveFollows(b);
  compileForces(b);
  buildPoints(d.points, b);
  buildVectors(d.vectors, b);
  buildBodies(d.bodies, b);
  buildRobot(d, b);
  // Where each motion is written, and every motion finite, before anything evaluates the model
  // (the loops' closure, the dynamics, the velocity sums' check).
  Model& m = scene.model;
  m.source = b.source;
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
    m.coordinates[i].where = b.coordinate_at[i];
    if (b.overridden.count(int(i)))
      m.coordinates[i].where = {1, int(m.coordinates[i].name.size()) + 2, true};
  }
  for (std::size_t i = 0; i < m.bases.size(); ++i) m.bases[i].where = b.base_at[i];
  checkMotions(b);
  buildLoops(d, b);
  buildShow(d.show, b);
  buildCamera(d.camera, b);
  const NumberCompiler number = b.numberCompiler();
  buildSceneDynamics(d, scene, number, b.coordinate_at);
  buildQuadrotors(
      d, scene, number,
      [&b](const SourceText& t, const std::string& w, const ExpressionSymbols* symbols) {
        return b.expression(t, w, false, symbols);
      });
  buildGraphical(d.graphical, b);
  buildAnnotations(d.annotations, b.source, scene, number);
  buildScenePanels(d, scene, number);
  buildStyles(d.styles, b.source, scene);
  buildLabels(d.labels, b);
  if (d.show.velocity_sum) checkVelocitySums(scene, *d.show.velocity_sum, b.source);
  checkOverridesUsed(b);
  for (LoopConstraint& l : m.loops) l.where = d.loops_at;
  checkLoopsClose(d, b);
  if (d.robot) checkUrdfLimits(*d.robot, b);
  return std::move(b.scene);
}

}  // namespace kinviz
