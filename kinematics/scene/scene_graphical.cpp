#include "kinematics/scene/scene_graphical.hpp"

#include <algorithm>
#include <string>

#include "kinematics/graphical/link_joints.hpp"
#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

namespace {

/// Most links of a polygon or of Kennedy's construction, and points per link (docs/limits.md):
/// n links have n (n - 1) / 2 centres, each tried against every third link.
constexpr std::size_t kMaxGraphicalLinks = 32;
constexpr std::size_t kMaxLinkPoints = 64;

std::vector<SourceText> names(const YAML::Node& node, const std::string& what, std::size_t most,
                              const YamlReader& r) {
  if (!node.IsSequence()) r.fail(node, what + " must be a list of names");
  if (node.size() > most)
    r.fail(node, what + " lists " + std::to_string(node.size()) + " names, expected at most " +
                     std::to_string(most));
  std::vector<SourceText> out;
  for (const auto& e : node) out.push_back(r.name(e, what));
  return out;
}

}  // namespace

void readGraphical(const YAML::Node& root, GraphicalDescription& out, const YamlReader& r) {
  const YAML::Node node = root[kGraphicalKey];
  if (!node) return;
  out.present = true;
  out.at = yamlLocation(node);
  r.checkKeys(node, {"polygons", "instant_centres", "curvature"}, "graphical");
  if (const YAML::Node p = node["polygons"]) {
    out.polygons_at = yamlLocation(p);
    r.checkKeys(p, {"links", "sliding"}, "graphical polygons");
    if (const YAML::Node links = p["links"]) {
      if (!links.IsSequence() || links.size() > kMaxGraphicalLinks)
        r.fail(links, "graphical polygons links must be a list of at most " +
                          std::to_string(kMaxGraphicalLinks) + " {body, points}");
      for (const auto& e : links) {
        r.checkKeys(e, {"body", "points"}, "polygon link");
        GraphicalDescription::Link l;
        l.at = yamlLocation(e);
        l.body = r.name(r.require(e, "body", "polygon link"), "polygon link body");
        const YAML::Node pts = r.require(e, "points", "polygon link");
        l.points = names(pts, "polygon link points", kMaxLinkPoints, r);
        if (l.points.size() < 2)
          r.fail(pts, "polygon link points lists " + std::to_string(l.points.size()) +
                          " point(s), expected at least two points of the body");
        out.links.push_back(l);
      }
    }
    if (const YAML::Node sliding = p["sliding"]) {
      if (!sliding.IsSequence() || sliding.size() > kMaxGraphicalLinks)
        r.fail(sliding, "graphical polygons sliding must be a list of at most " +
                            std::to_string(kMaxGraphicalLinks) + " {point, on}");
      for (const auto& e : sliding) {
        r.checkKeys(e, {"point", "on"}, "sliding point");
        out.sliding.push_back({r.name(r.require(e, "point", "sliding point"), "sliding point"),
                               r.name(r.require(e, "on", "sliding point"), "sliding point on")});
      }
    }
  }
  if (const YAML::Node c = node["instant_centres"]) {
    out.instant_centres_at = yamlLocation(c);
    out.instant_centres = names(c, "graphical instant_centres", kMaxGraphicalLinks, r);
  }
  if (const YAML::Node c = node["curvature"]) {
    r.checkKeys(c, {"body", "points"}, "graphical curvature");
    GraphicalDescription::Curvature cv;
    cv.body = r.name(r.require(c, "body", "graphical curvature"), "graphical curvature body");
    if (const YAML::Node pts = c["points"])
      cv.points = names(pts, "graphical curvature points", kMaxLinkPoints, r);
    out.curvature = cv;
  }
}

void buildGraphical(const GraphicalDescription& d, BuildContext& b) {
  if (!d.present) return;
  const Model& m = b.scene.model;
  if (const std::optional<int> f = firstSpatialFrame(m))
    b.fail(d.at,
           "graphical constructions need a planar mechanism (every motion in the xy plane "
           "of I), but frame '" +
               m.frames[std::size_t(*f)].name + "' moves out of it; expected a planar scene");
  GraphicalSpec& g = b.scene.graphical;
  const auto frameName = [&](int f) { return "'" + m.frames[std::size_t(f)].name + "'"; };
  for (const GraphicalDescription::Link& l : d.links) {
    PolygonLink link;
    link.frame = b.frameRef(l.body, "polygon link body");
    for (const SourceText& p : l.points) {
      const int point = b.pointRef(p, "polygon link point");
      if (!pointOnLink(m, point, link.frame))
        b.fail(p.at, "point '" + p.text + "' is not on body " + frameName(link.frame) +
                         " (neither fixed to it nor at a pin joining it), expected a point of "
                         "the body");
      if (std::find(link.points.begin(), link.points.end(), point) != link.points.end())
        b.fail(p.at, "point '" + p.text + "' is listed twice for body " + frameName(link.frame) +
                         ", expected each point once");
      link.points.push_back(point);
    }
    g.polygons.links.push_back(link);
  }
  for (const GraphicalDescription::Sliding& s : d.sliding) {
    SlidingPoint sp;
    sp.point = b.pointRef(s.point, "sliding point");
    sp.link = b.frameRef(s.on, "sliding point on");
    if (linkOf(m, m.points[std::size_t(sp.point)].frame).root == linkOf(m, sp.link).root)
      b.fail(s.on.at, "point '" + s.point.text + "' is fixed to " + frameName(sp.link) +
                          ", it cannot slide on it; expected the link it slides along");
    g.polygons.sliding.push_back(sp);
  }
  if (d.instant_centres) {
    std::vector<int> roots;
    for (const SourceText& n : *d.instant_centres) {
      const int f = b.frameRef(n, "graphical instant_centres");
      const int root = linkOf(m, f).root;
      if (std::find(roots.begin(), roots.end(), root) != roots.end())
        b.fail(n.at, "frame '" + n.text +
                         "' is on a link listed before (welded to it), "
                         "expected each link of the linkage once");
      roots.push_back(root);
      g.instant_centres.push_back(f);
    }
    if (g.instant_centres.size() < 3)
      b.fail(d.instant_centres_at,
             "graphical instant_centres lists " + std::to_string(g.instant_centres.size()) +
                 " link(s), expected at least three (the ground first) for Kennedy's construction");
  }
  if (d.curvature) {
    const int f = b.frameRef(d.curvature->body, "graphical curvature body");
    if (linkOf(m, f).root == 0)
      b.fail(d.curvature->body.at, "frame '" + d.curvature->body.text +
                                       "' is the ground, which does not move; expected a moving "
                                       "link for the curvature of its motion");
    g.curvature_body = f;
    for (const SourceText& p : d.curvature->points) {
      const int point = b.pointRef(p, "graphical curvature point");
      if (!pointOnLink(m, point, f))
        b.fail(p.at, "point '" + p.text + "' is not on body " + frameName(f) +
                         " (neither fixed to it nor at a pin joining it), expected a point of "
                         "the body");
      if (std::find(g.curvature_points.begin(), g.curvature_points.end(), point) !=
          g.curvature_points.end())
        b.fail(p.at, "point '" + p.text +
                         "' is listed twice for the curvature, expected each "
                         "point once");
      g.curvature_points.push_back(point);
    }
  }
}

}  // namespace kinviz
