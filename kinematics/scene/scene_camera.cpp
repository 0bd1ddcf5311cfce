#include "kinematics/scene/scene_camera.hpp"

#include <string>

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

void readCamera(const YAML::Node& root, CameraDescription& out, const YamlReader& r) {
  const YAML::Node node = root[kCameraKey];
  if (!node) return;
  CameraDescription& c = out;
  r.checkKeys(node,
              {"projection", "eye", "target", "up", "half_height", "fov", "azimuth", "elevation",
               "margin", "focus", "fit"},
              "camera");
  if (const YAML::Node p = node["projection"]) {
    const std::string s = r.text(p, "camera projection");
    if (s != "orthographic" && s != "perspective")
      r.fail(p, "camera projection must be orthographic or perspective (got '" + s + "')");
    c.orthographic = s == "orthographic";
  }
  c.eye = r.optionalVec3(node["eye"], "camera eye");
  c.target = r.optionalVec3(node["target"], "camera target");
  c.up = r.optionalVec3(node["up"], "camera up");
  c.half_height = r.optionalScalar(node["half_height"], "camera half_height");
  c.fov = r.optionalScalar(node["fov"], "camera fov (degrees)");
  c.azimuth = r.optionalScalar(node["azimuth"], "camera azimuth (degrees)");
  c.elevation = r.optionalScalar(node["elevation"], "camera elevation (degrees)");
  c.margin = r.optionalScalar(node["margin"], "camera margin");
  if (const YAML::Node f = node["focus"]) c.focus = r.name(f, "camera focus");
  if (const YAML::Node f = node["fit"]) {
    const std::string s = r.text(f, "camera fit");
    if (s != "all" && s != "mechanism")
      r.fail(f, "camera fit '" + s +
                    "' is not a fit, expected all (everything drawn) or mechanism (all but the "
                    "arrows, so arrow scales move nothing)");
    c.fit_arrows = s == "all";
  }
}

void buildCamera(const CameraDescription& d, BuildContext& b) {
  CameraSpec& c = b.scene.camera;
  if (d.orthographic) c.orthographic = *d.orthographic;
  if (d.eye) c.eye = b.vec3(*d.eye, "camera eye");
  if (d.target) c.target = b.vec3(*d.target, "camera target");
  if (d.up) c.up = b.vec3(*d.up, "camera up");
  if (d.half_height) c.half_height = b.positive(*d.half_height, "camera half_height");
  if (d.fov) c.fovy_deg = b.positive(*d.fov, "camera fov (degrees)");
  if (d.azimuth) c.azimuth_deg = b.number(*d.azimuth, "camera azimuth (degrees)");
  if (d.elevation) c.elevation_deg = b.number(*d.elevation, "camera elevation (degrees)");
  if (d.margin) c.margin = b.number(*d.margin, "camera margin");
  if (d.focus) c.focus = b.frameRef(*d.focus, "camera focus");
  if (d.fit_arrows) c.fit_arrows = *d.fit_arrows;
  // A focused still is fitted to its part: a fixed eye or size would leave nothing to fit.
  if (d.focus && (d.eye || d.half_height))
    b.fail(d.focus->at,
           "camera focus frames the still by fitting the camera, so it takes azimuth and "
           "elevation, not a fixed eye or half_height");
}

}  // namespace kinviz
