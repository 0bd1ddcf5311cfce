#include "kinematics/scene/scene_loops.hpp"

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/loop_closure.hpp"
#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/scene_description.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

void readLoops(const YAML::Node& root, SceneDescription& scene, const YamlReader& r) {
  const YAML::Node node = root[kLoopsKey];
  if (!node) return;
  scene.has_loops = true;
  scene.loops_at = yamlLocation(node);
  if (!node.IsSequence()) r.fail(node, "loops must be a list");
  for (const auto& l : node) {
    r.checkKeys(l, {"name", "a", "b", "components"}, "loop");
    LoopDescription d;
    d.name = l["name"] ? r.text(l["name"], "loop name")
                       : "loop" + std::to_string(scene.loops.size() + 1);
    const auto end = [&](const char* key, SourceText& frame, std::optional<SourceVector>& p) {
      const YAML::Node e = r.require(l, key, "loop '" + d.name + "'");
      r.checkKeys(e, {"frame", "position"}, "loop end");
      frame = r.name(r.require(e, "frame", "loop end"), "loop end frame");
      p = r.optionalVec3(e["position"], "loop end position");
    };
    end("a", d.frame_a, d.a);
    end("b", d.frame_b, d.b);
    if (const YAML::Node c = l["components"]) {
      if (!c.IsSequence() || c.size() == 0) r.fail(c, "loop components must be a list of x, y, z");
      d.components.emplace();
      for (const auto& k : c) d.components->push_back(r.axis(k, "loop component"));
    }
    scene.loops.push_back(d);
  }
}

void buildLoops(const SceneDescription& d, BuildContext& b) {
  if (!d.has_loops) {
    const std::vector<Coordinate>& cs = b.scene.model.coordinates;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (cs[i].kind == MotionKind::Solved)
        b.fail(b.coordinate_at[i], "coordinate '" + cs[i].name +
                                       "' is marked {solve: ...} but the scene has no loops; "
                                       "expected a loops: list whose equations determine it");
    }
    return;
  }
  for (const LoopDescription& l : d.loops) {
    LoopConstraint loop;
    loop.name = l.name;
    loop.frame_a = b.frameRef(l.frame_a, "loop end frame");
    if (l.a) loop.a = b.vec3(*l.a, "loop end position");
    loop.frame_b = b.frameRef(l.frame_b, "loop end frame");
    if (l.b) loop.b = b.vec3(*l.b, "loop end position");
    if (l.components) {
      loop.components.clear();
      for (const Axis k : *l.components) loop.components.push_back(axisIndex(k));
    }
    b.scene.model.loops.push_back(loop);
  }
  const int eq = b.scene.model.loopEquationCount(), unknown = b.scene.model.solvedCount();
  if (eq != unknown)
    b.fail(d.loops_at, "the loops give " + std::to_string(eq) + " equations but " +
                           std::to_string(unknown) +
                           " coordinates are marked {solve: ...}; they must be equal");
}

// A loop that cannot close at the start is an input error too: say so now.
void checkLoopsClose(const SceneDescription& d, const BuildContext& b) {
  if (b.scene.model.loops.empty()) return;
  Data data(b.scene.model);
  try {
    evaluate(b.scene.model, data, b.scene.model.start_time);
  } catch (const LoopError& e) {
    b.fail(d.loops_at, e.what() + b.overridesNote());
  }
}

}  // namespace kinviz
