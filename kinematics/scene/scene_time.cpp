#include "kinematics/scene/scene_time.hpp"

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

void readTime(const YAML::Node& root, TimeDescription& out, const YamlReader& r) {
  const YAML::Node node = root[kTimeKey];
  if (!node) return;
  r.checkKeys(node, {"start", "end", "fps", "figure", "step"}, "time");
  TimeDescription& t = out;
  t.present = true;
  t.at = yamlLocation(node);
  t.start = r.optionalScalar(node["start"], "time start");
  t.end = r.optionalScalar(node["end"], "time end");
  t.fps = r.optionalScalar(node["fps"], "time fps");
  t.step = r.optionalScalar(node["step"], "time step");
  if (const YAML::Node f = node["figure"]) {
    if (f.IsSequence()) {
      for (const auto& e : f) t.figure.push_back(r.scalar(e, "figure time"));
    } else {
      t.figure.push_back(r.scalar(f, "figure time"));
    }
  }
}

void buildTime(const TimeDescription& t, BuildContext& b) {
  if (!t.present) return;
  Model& m = b.scene.model;
  if (t.start) m.start_time = b.number(*t.start, "time start");
  if (t.end) m.end_time = b.number(*t.end, "time end");
  if (!(m.end_time > m.start_time)) b.fail(t.at, "time end must be after time start");
  if (t.fps) b.scene.fps = b.positive(*t.fps, "time fps");
  if (t.step) m.integration_step = b.positive(*t.step, "time step");
  for (const SourceText& f : t.figure) b.scene.figure_times.push_back(b.number(f, "figure time"));
}

}  // namespace kinviz
