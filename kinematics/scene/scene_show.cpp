#include "kinematics/scene/scene_show.hpp"

#include <iterator>
#include <string>

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

namespace {

std::optional<NameList> optionalFrames(const YAML::Node& node, const std::string& what,
                                       const YamlReader& r) {
  if (!node) return std::nullopt;
  return r.nameList(node, what, "frame");
}

std::optional<NameList> optionalPoints(const YAML::Node& node, const std::string& what,
                                       const YamlReader& r) {
  if (!node) return std::nullopt;
  return r.nameList(node, what, "point");
}

std::vector<int> frameList(const NameList& node, const std::string& what, const BuildContext& b) {
  std::vector<int> out;
  if (node.all) {
    for (std::size_t i = 0; i < b.scene.model.frames.size(); ++i) out.push_back(int(i));
    return out;
  }
  for (const auto& n : node.names) out.push_back(b.frameRef(n, what));
  return out;
}

std::vector<int> pointList(const NameList& node, const std::string& what, const BuildContext& b) {
  std::vector<int> out;
  if (node.all) {
    for (std::size_t i = 0; i < b.scene.model.points.size(); ++i) out.push_back(int(i));
    return out;
  }
  for (const auto& n : node.names) out.push_back(b.pointRef(n, what));
  return out;
}

}  // namespace

void readShow(const YAML::Node& root, ShowDescription& out, const YamlReader& r) {
  const YAML::Node node = root[kShowKey];
  if (!node) return;
  ShowDescription& s = out;
  s.present = true;
  std::vector<std::string> keys{
      "frames",          "frame_size",       "labels",       "vectors", "points", "velocity",
      "acceleration",    "angular_velocity", "velocity_sum", "traces",  "icr",    "centrodes",
      "instant_centres", "screw_axis",       "grid",         "scale",   "planar"};
  keys.insert(keys.end(), std::begin(kShowDynamicsKeys), std::end(kShowDynamicsKeys));
  r.checkKeys(node, keys, "show");
  readShowDynamics(node, s.dynamics, r);
  s.frames = optionalFrames(node["frames"], "show frames", r);
  s.frame_size = r.optionalScalar(node["frame_size"], "show frame_size");
  s.labels = r.optionalBoolean(node["labels"], "show labels");
  s.vectors = r.optionalBoolean(node["vectors"], "show vectors");
  s.points = optionalPoints(node["points"], "show points", r);
  s.velocity = optionalPoints(node["velocity"], "show velocity", r);
  s.acceleration = optionalPoints(node["acceleration"], "show acceleration", r);
  s.angular_velocity = optionalFrames(node["angular_velocity"], "show angular_velocity", r);
  if (const YAML::Node vs = node["velocity_sum"]) {
    if (!vs.IsSequence()) r.fail(vs, "show velocity_sum must be a list of {point, base, frame}");
    s.velocity_sum.emplace();
    for (const auto& e : vs) {
      r.checkKeys(e, {"point", "base", "frame"}, "velocity_sum");
      s.velocity_sum->push_back(
          {r.name(r.require(e, "point", "velocity_sum"), "velocity_sum point"),
           r.name(r.require(e, "base", "velocity_sum"), "velocity_sum base"),
           r.name(r.require(e, "frame", "velocity_sum"), "velocity_sum frame")});
    }
  }
  s.traces = optionalPoints(node["traces"], "show traces", r);
  s.icr = optionalFrames(node["icr"], "show icr", r);
  if (const YAML::Node c = node["centrodes"]) {
    if (!c.IsSequence())
      r.fail(c, "show centrodes must be a list of frames or {frame, relative_to}");
    s.centrodes.emplace();
    for (const auto& e : c) {
      if (e.IsScalar()) {
        s.centrodes->push_back({r.name(e, "centrode frame"), std::nullopt});
      } else {
        r.checkKeys(e, {"frame", "relative_to"}, "centrode");
        s.centrodes->push_back({r.name(r.require(e, "frame", "centrode"), "centrode frame"),
                                r.optionalName(e["relative_to"], "centrode relative_to")});
      }
    }
  }
  s.instant_centres = optionalFrames(node["instant_centres"], "show instant_centres", r);
  s.screw_axis = optionalFrames(node["screw_axis"], "show screw_axis", r);
  s.grid = r.optionalBoolean(node["grid"], "show grid");
  s.planar = r.optionalBoolean(node["planar"], "show planar");
  if (const YAML::Node sc = node["scale"]) {
    r.checkKeys(sc, {"velocity", "acceleration", "angular_velocity", "units"}, "show scale");
    if (const YAML::Node u = sc["units"]) {
      const std::string units = r.text(u, "show scale units");
      if (units != "world" && units != "pixels")
        r.fail(u, "show scale units must be world or pixels (got '" + units + "')");
      s.scale_in_pixels = units == "pixels";
    }
    s.velocity_scale = r.optionalScalar(sc["velocity"], "velocity scale");
    s.acceleration_scale = r.optionalScalar(sc["acceleration"], "acceleration scale");
    s.angular_velocity_scale = r.optionalScalar(sc["angular_velocity"], "angular_velocity scale");
  }
}

void buildShow(const ShowDescription& d, BuildContext& b) {
  DisplaySpec& s = b.scene.show;
  if (!d.present) {
    for (std::size_t i = 0; i < b.scene.model.frames.size(); ++i) s.frames.push_back(int(i));
    return;
  }
  if (d.frames) s.frames = frameList(*d.frames, "show frames", b);
  if (d.frame_size) s.frame_size = b.positive(*d.frame_size, "show frame_size");
  if (d.labels) s.labels = *d.labels;
  if (d.vectors) s.vectors = *d.vectors;
  if (d.points) s.points = pointList(*d.points, "show points", b);
  if (d.velocity) s.velocity = pointList(*d.velocity, "show velocity", b);
  if (d.acceleration) s.acceleration = pointList(*d.acceleration, "show acceleration", b);
  if (d.angular_velocity)
    s.angular_velocity = frameList(*d.angular_velocity, "show angular_velocity", b);
  if (d.velocity_sum) {
    for (const auto& e : *d.velocity_sum) {
      s.velocity_sums.push_back({b.pointRef(e.point, "velocity_sum point"),
                                 b.pointRef(e.base, "velocity_sum base"),
                                 b.frameRef(e.frame, "velocity_sum frame")});
    }
  }
  if (d.traces) s.traces = pointList(*d.traces, "show traces", b);
  if (d.icr) s.icr = frameList(*d.icr, "show icr", b);
  if (d.centrodes) {
    for (const auto& e : *d.centrodes) {
      s.centrodes.push_back(
          {b.frameRef(e.frame, "centrode frame"),
           e.relative_to ? b.frameRef(*e.relative_to, "centrode relative_to") : 0});
    }
  }
  if (d.instant_centres)
    s.instant_centres = frameList(*d.instant_centres, "show instant_centres", b);
  if (d.screw_axis) s.screw_axes = frameList(*d.screw_axis, "show screw_axis", b);
  if (d.grid) s.grid = *d.grid;
  if (d.planar) s.planar = *d.planar;
  if (d.scale_in_pixels) s.scale_in_pixels = *d.scale_in_pixels;
  if (d.velocity_scale) s.velocity_scale = b.positive(*d.velocity_scale, "velocity scale");
  if (d.acceleration_scale)
    s.acceleration_scale = b.positive(*d.acceleration_scale, "acceleration scale");
  if (d.angular_velocity_scale)
    s.angular_velocity_scale = b.positive(*d.angular_velocity_scale, "angular_velocity scale");
}

}  // namespace kinviz
