#include "kinematics/scene/scene_bodies.hpp"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <string>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/mesh/mesh_cache.hpp"
#include "kinematics/scene/scene_dynamics.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

const char* bodyShapeName(BodyShape shape) {
  switch (shape) {
    case BodyShape::Box:
      return "box";
    case BodyShape::Cylinder:
      return "cylinder";
    case BodyShape::Sphere:
      return "sphere";
    case BodyShape::Capsule:
      return "capsule";
    case BodyShape::Cone:
      return "cone";
    case BodyShape::Link:
      return "link";
    case BodyShape::Mesh:
      return "mesh";
  }
  return "box";
}

namespace {

// A colour: a name, '#rrggbb' or [r, g, b(, a)] (the numbers compiled by the builder).
ColorDescription readColor(const YAML::Node& node, const std::string& what, const YamlReader& r) {
  ColorDescription c;
  c.at = yamlLocation(node);
  if (node.IsSequence()) {
    if (node.size() != 3 && node.size() != 4)
      r.fail(node, what + " must be [r, g, b] or [r, g, b, a] in 0..1, '#rrggbb' or a colour name");
    for (std::size_t i = 0; i < node.size(); ++i) c.components.push_back(r.scalar(node[i], what));
    return c;
  }
  const std::string s = r.text(node, what);
  c.fixed = r.namedColor(node, s, what);
  return c;
}

Rgba buildColor(const ColorDescription& node, const std::string& what, const BuildContext& b) {
  if (node.fixed) return *node.fixed;
  Rgba c{0, 0, 0, 1};
  for (std::size_t i = 0; i < node.components.size(); ++i) {
    const double v = b.number(node.components[i], what);
    if (v < 0.0 || v > 1.0)
      b.fail(node.components[i].at, what + " components must be between 0 and 1");
    c[i] = float(v);
  }
  return c;
}

}  // namespace

void readBodies(const YAML::Node& root, std::vector<BodyDescription>& out, const YamlReader& r) {
  const YAML::Node node = root[kBodiesKey];
  if (!node) return;
  if (!node.IsSequence()) r.fail(node, "bodies must be a list");
  static const BodyShape shapes[] = {BodyShape::Box,     BodyShape::Cylinder, BodyShape::Sphere,
                                     BodyShape::Capsule, BodyShape::Cone,     BodyShape::Link,
                                     BodyShape::Mesh};
  for (const auto& b : node) {
    r.checkKeys(b,
                {"name", "frame", "shape", "size", "radius", "length", "height", "from", "to",
                 "width", "position", "rotation", "color", "file", "scale", kBodyDynamicsKeys[0],
                 kBodyDynamicsKeys[1]},
                "body");
    BodyDescription d;
    d.at = yamlLocation(b);
    d.frame = r.name(r.require(b, "frame", "body"), "body frame");
    d.name = r.optionalName(b["name"], "body name");
    if (b["shape"]) {
      const std::string shape = r.text(b["shape"], "body shape");
      const auto found = std::find_if(std::begin(shapes), std::end(shapes),
                                      [&](BodyShape v) { return bodyShapeName(v) == shape; });
      if (found == std::end(shapes)) {
        std::vector<std::string> names;
        for (const BodyShape v : shapes) names.push_back(bodyShapeName(v));
        r.fail(b["shape"], "unknown body shape '" + shape + "'" + didYouMean(shape, names) +
                               "; expected box, cylinder, sphere, capsule, cone, link or mesh");
      }
      d.shape = *found;
    }
    const std::string what = "body '" + (d.name ? d.name->text : d.frame.text) + "'";
    if (d.shape == BodyShape::Link) {
      d.from = r.optionalVec3(b["from"], what + " from");
      d.to = r.vec3(r.require(b, "to", what), what + " to");
      d.width = r.optionalScalar(b["width"], what + " width");
    } else if (d.shape == BodyShape::Box) {
      d.size = r.optionalVec3(b["size"], what + " size");
    } else if (d.shape == BodyShape::Mesh) {
      d.file = r.boundedScalar(r.require(b, "file", what), what + " file", " must be a file name",
                               kMaxMeshPathLength);
      if (const YAML::Node s = b["scale"]) {
        if (s.IsSequence()) {
          if (s.size() != 3) r.fail(s, what + " scale must be a number or [sx, sy, sz]");
          d.scale_xyz = r.vec3(s, what + " scale");
        } else {
          d.scale = r.scalar(s, what + " scale");
        }
      }
    } else {
      d.radius = r.scalar(r.require(b, "radius", what), what + " radius");
      if (d.shape != BodyShape::Sphere) {
        const YAML::Node l = b["length"] ? b["length"] : b["height"];
        if (!l) r.fail(b, what + " needs the key 'length'");
        d.length = r.scalar(l, what + " length");
      }
    }
    if (d.shape != BodyShape::Mesh)
      for (const char* key : {"file", "scale"})
        if (b[key])
          r.fail(b[key], what + " is a " + bodyShapeName(d.shape) + ": '" + key +
                             "' is a key of shape: mesh");
    d.position = r.optionalVec3(b["position"], what + " position");
    if (b["rotation"]) d.rotation = r.rotation(b["rotation"], what + " rotation");
    if (b["color"]) d.color = readColor(b["color"], what + " color", r);
    readBodyMass(b, d, r);
    out.push_back(d);
  }
}

void buildBodies(const std::vector<BodyDescription>& bodies, BuildContext& b) {
  for (const BodyDescription& d : bodies) {
    BodySpec body;
    body.frame = b.frameRef(d.frame, "body frame");
    body.name = d.name ? d.name->text : b.scene.model.frames[body.frame].name;
    body.shape = d.shape;
    const std::string what = "body '" + body.name + "'";
    if (body.shape == BodyShape::Link) {
      body.from = d.from ? b.vec3(*d.from, what + " from") : Eigen::Vector3d::Zero();
      body.to = b.vec3(*d.to, what + " to");
      body.width = d.width ? b.positive(*d.width, what + " width") : 0.08;
    } else if (body.shape == BodyShape::Box) {
      body.size = d.size ? b.vec3(*d.size, what + " size") : Eigen::Vector3d(0.2, 0.2, 0.2);
      if (body.size.minCoeff() <= 0.0) b.fail(d.size->at, what + " size must be positive");
    } else if (body.shape == BodyShape::Mesh) {
      body.size = Eigen::Vector3d::Ones();
      if (d.scale) body.size.setConstant(b.number(*d.scale, what + " scale"));
      if (d.scale_xyz) body.size = b.vec3(*d.scale_xyz, what + " scale");
      if (body.size.cwiseAbs().minCoeff() == 0.0)
        b.fail(d.scale ? d.scale->at : d.scale_xyz->at, what + " scale must not be zero");
      body.mesh_file = d.file->text;
      // Relative to the scene file's folder ("builtin:" scenes: the working folder).
      std::filesystem::path path(body.mesh_file);
      if (path.is_relative() && b.source.rfind("builtin:", 0) != 0)
        path = std::filesystem::path(b.source).parent_path() / path;
      try {
        body.mesh = loadMesh(path.lexically_normal().string(), body.size);
      } catch (const MeshError& e) {
        b.fail(d.file->at,
               what + " mesh '" + path.lexically_normal().string() + "': " + e.message());
      }
    } else {
      const double radius = b.positive(*d.radius, what + " radius");
      double length = radius;
      if (body.shape != BodyShape::Sphere) length = b.positive(*d.length, what + " length");
      body.size = Eigen::Vector3d(radius, radius, length);
    }
    if (d.position) body.offset = b.vec3(*d.position, what + " position");
    if (d.rotation) body.R = b.rotation(*d.rotation, what + " rotation");
    if (d.color) body.color = buildColor(*d.color, what + " color", b);
    b.scene.bodies.push_back(body);
  }
}

}  // namespace kinviz
