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
    r.checkKeys(p, {"name", "label", "frame", "position", "contact"}, "point");
    PointDescription d;
    d.name = r.name(r.require(p, "name", "point"), "point name");
    d.label = r.optionalLabel(p["label"], "point label");
    d.frame = r.optionalName(p["frame"], "point frame");
    d.position = r.optionalVec3(p["position"], "point '" + d.name.text + "' position");
    d.contact = r.optionalName(p["contact"], "point contact");
    if (d.contact && (d.frame || d.position))
      r.fail(p["contact"], "point '" + d.name.text +
                               "': contact names the wheel, the point's frame and place follow "
                               "from it; expected contact without frame and position");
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

namespace {

/// `contact: W`: the point of wheel W where it touches its track, moving over the wheel (a fixed
/// point of the joint's carrier node) while its velocity is that of W's material point there.
void locateOnContact(const SourceText& wheel, Point& pt, BuildContext& b) {
  pt.frame = b.frameRef(wheel, "point contact");
  const auto site = b.rolling_contacts.find(wheel.text);
  if (site == b.rolling_contacts.end()) {
    std::string rolling;
    for (const auto& [name, s] : b.rolling_contacts)
      rolling += (rolling.empty() ? "" : ", ") + name;
    b.fail(wheel.at,
           "point '" + pt.name + "' contact: frame '" + wheel.text +
               "' does not roll; expected a frame with a rolling or rolling_on_circle "
               "joint" +
               (rolling.empty() ? std::string(" (the scene has none)") : " (" + rolling + ")"));
  }
  const auto& nodes = b.scene.model.nodes;
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (nodes[n].name == site->second.node) pt.located_on = int(n);
  pt.position = site->second.position;
}

}  // namespace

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
    if (p.contact) locateOnContact(*p.contact, pt, b);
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
