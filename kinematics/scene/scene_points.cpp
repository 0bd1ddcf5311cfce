#include "kinematics/scene/scene_points.hpp"

#include <string>
#include <unordered_set>

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

void readPoints(const YAML::Node& root, std::vector<PointDescription>& out, const YamlReader& r) {
  const YAML::Node node = root[kPointsKey];
  if (!node) return;
  if (!node.IsSequence()) r.fail(node, "points must be a list");
  for (const auto& p : node) {
    r.checkKeys(p, {"name", "label", "frame", "position"}, "point");
    PointDescription d;
    d.name = r.name(r.require(p, "name", "point"), "point name");
    d.label = r.optionalLabel(p["label"], "point label");
    d.frame = r.optionalName(p["frame"], "point frame");
    d.position = r.optionalVec3(p["position"], "point '" + d.name.text + "' position");
    out.push_back(d);
  }
}

void readVectors(const YAML::Node& root, std::vector<VectorDescription>& out, const YamlReader& r) {
  const YAML::Node node = root[kVectorsKey];
  if (!node) return;
  if (!node.IsSequence()) r.fail(node, "vectors must be a list");
  for (const auto& v : node) {
    r.checkKeys(v, {"name", "label", "from", "to", "in"}, "vector");
    VectorDescription d;
    d.from = r.name(r.require(v, "from", "vector"), "vector start");
    d.to = r.name(r.require(v, "to", "vector"), "vector end");
    d.name = r.optionalName(v["name"], "vector name");
    d.label = r.optionalLabel(v["label"], "vector label");
    d.in = r.optionalName(v["in"], "vector frame");
    out.push_back(d);
  }
}

void buildPoints(const std::vector<PointDescription>& points, BuildContext& b) {
  std::unordered_set<std::string> point_names;
  for (const PointDescription& p : points) {
    Point pt;
    pt.name = p.name.text;
    if (!point_names.insert(pt.name).second)
      b.fail(p.name.at, "duplicate point name '" + pt.name + "'");
    pt.label = p.label ? p.label->text : pt.name;
    pt.frame = p.frame ? b.frameRef(*p.frame, "point frame") : 0;
    if (p.position) pt.position = b.vec3(*p.position, "point '" + pt.name + "' position");
    b.scene.model.points.push_back(pt);
  }
}

void buildVectors(const std::vector<VectorDescription>& vectors, BuildContext& b) {
  for (const VectorDescription& v : vectors) {
    VectorSpec vs;
    vs.from = b.pointRef(v.from, "vector start");
    vs.to = b.pointRef(v.to, "vector end");
    const auto& pts = b.scene.model.points;
    vs.name = v.name ? v.name->text : "r_" + pts[vs.from].name + pts[vs.to].name;
    vs.label = v.label ? v.label->text : vs.name;
    vs.expressed_in = v.in ? b.frameRef(*v.in, "vector frame") : 0;
    b.scene.model.vectors.push_back(vs);
  }
}

}  // namespace kinviz
