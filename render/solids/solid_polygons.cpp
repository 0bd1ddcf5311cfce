#include "render/solids/solid_polygons.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "kinematics/scene/mesh/triangle_mesh.hpp"
#include "render/finish/msaa_regions.hpp"
#include "render/finish/screen_geometry.hpp"
#include "render/solids/polygon_depth_order.hpp"
#include "render/solids/solid_outline.hpp"
#include "render/solids/unit_meshes.hpp"

namespace kinviz::render {
namespace {

using Unit = SolidPart::Unit;

/// One unit mesh scaled and placed (screen_geometry.hpp), and which of its faces to keep: a
/// capsule's cylinder without its caps and its end spheres without the halves inside the
/// cylinder, so that a capsule is one convex surface (no hidden faces to order and cut).
struct Part {
  Unit unit;
  Eigen::Matrix4f model;
  enum Keep { All, Side, Upper, Lower } keep = All;
};

/// The parts of a solid grown by `grow` world units (solidParts: a capsule is its cylinder and
/// the spheres at +z and -z, in that order).
std::vector<Part> partsOf(const Mesh& mesh, float grow) {
  std::vector<Part> out;
  const std::vector<SolidPart> parts = solidParts(mesh, grow);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    Part::Keep keep = Part::All;
    if (mesh.shape == Shape::Capsule)
      keep = i == 0 ? Part::Side : i == 1 ? Part::Upper : Part::Lower;
    out.push_back({parts[i].unit, parts[i].model, keep});
  }
  return out;
}

/// The unit meshes of one call, made on first use per (unit, level of detail).
class UnitMeshes {
 public:
  const UnitMesh& get(Unit unit, int detail) {
    const auto key = std::make_pair(static_cast<int>(unit), unit == Unit::Box ? 0 : detail);
    auto it = meshes_.find(key);
    if (it != meshes_.end()) return it->second;
    const int n = kRoundSegments[std::size_t(detail)];
    UnitMesh mesh;
    switch (unit) {
      case Unit::Box:
        mesh = unitBox();
        break;
      case Unit::Cylinder:
        mesh = unitCylinder(n);
        break;
      case Unit::Sphere:
        mesh = unitSphere(n / 2, n);
        break;
      case Unit::Cone:
        mesh = unitCone(n);
        break;
    }
    return meshes_.emplace(key, std::move(mesh)).first->second;
  }

 private:
  std::map<std::pair<int, int>, UnitMesh> meshes_;
};

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

/// A face of a unit mesh: its vertex indices around it (counter-clockwise from outside).
struct Face {
  std::vector<std::uint32_t> corners;
};

bool sameNormal(const MeshVertex& a, const MeshVertex& b) {
  return std::abs(a.normal[0] - b.normal[0]) < 1e-6f &&
         std::abs(a.normal[1] - b.normal[1]) < 1e-6f && std::abs(a.normal[2] - b.normal[2]) < 1e-6f;
}

// The triangles of a unit mesh joined into faces: the two triangles of each quad (a, b, c) +
// (a, c, d), and the fans of flat caps, so that one face is one polygon without inner seams.
std::vector<Face> facesOf(const UnitMesh& mesh) {
  std::vector<Face> faces;
  const auto& idx = mesh.indices;
  const auto flat = [&](const Face& f) {
    for (const std::uint32_t k : f.corners) {
      if (!sameNormal(mesh.vertices[k], mesh.vertices[f.corners[0]])) return false;
    }
    return true;
  };
  for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
    const std::uint32_t a = idx[t], b = idx[t + 1], c = idx[t + 2];
    if (!faces.empty()) {
      Face& f = faces.back();
      const bool continues = f.corners.front() == a && f.corners.back() == b;
      const bool is_flat = flat(f) && sameNormal(mesh.vertices[a], mesh.vertices[c]);
      if (continues && (is_flat || f.corners.size() == 3)) {
        if (c != f.corners[1]) {
          f.corners.push_back(c);
        } else {
          // The triangle that closes a fan around its centre: the face is the whole rim.
          f.corners.erase(f.corners.begin());
        }
        continue;
      }
    }
    faces.push_back({{a, b, c}});
  }
  return faces;
}

/// A shade that is linear over a face's plane: s(x) = s0 + su (x - o).u + sv (x - o).v.
struct LinearShade {
  Eigen::Vector3f origin{0, 0, 0}, u{1, 0, 0}, v{0, 1, 0};
  float s0 = 1, su = 0, sv = 0;

  float operator()(const Eigen::Vector3f& x) const {
    const Eigen::Vector3f d = x - origin;
    return s0 + su * d.dot(u) + sv * d.dot(v);
  }

  /// Least squares through the corners' shades; `normal` is the face's unit normal.
  static LinearShade fit(const std::vector<Eigen::Vector3f>& corners,
                         const std::vector<float>& shades, const Eigen::Vector3f& normal) {
    LinearShade f;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& p : corners) centre += p;
    f.origin = centre / float(corners.size());
    f.u = normal.unitOrthogonal();
    f.v = normal.cross(f.u);
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d atb = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const Eigen::Vector3f d = corners[k] - f.origin;
      const Eigen::Vector3d row(1.0, d.dot(f.u), d.dot(f.v));
      ata += row * row.transpose();
      atb += row * double(shades[k]);
    }
    const Eigen::Vector3d x = ata.ldlt().solve(atb);
    if (x.allFinite()) {
      f.s0 = float(x[0]), f.su = float(x[1]), f.sv = float(x[2]);
    } else {
      float mean = 0;
      for (const float s : shades) mean += s;
      f.s0 = mean / float(shades.size());
    }
    return f;
  }
};

// Gives `poly` (pixel points) a linear gradient through its corners' shades (least squares
// in pixels), or one flat colour when the shade hardly changes across it.
void setGradient(ShadedPolygon& poly, const Color& base, const std::vector<float>& shades) {
  const std::size_t n = poly.points.size();
  Eigen::Vector2f centre = Eigen::Vector2f::Zero();
  float mean = 0;
  for (std::size_t k = 0; k < n; ++k) {
    centre += poly.points[k];
    mean += shades[k];
  }
  centre /= float(n);
  mean /= float(n);
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2f d = poly.points[k] - centre;
    const Eigen::Vector3d row(1.0, d.x(), d.y());
    ata += row * row.transpose();
    atb += row * double(shades[k]);
  }
  const Eigen::Vector3d x = ata.ldlt().solve(atb);
  const auto colour = [&](float s) { return Color{base.r * s, base.g * s, base.b * s, base.a}; };
  poly.color = colour(mean);
  if (!x.allFinite()) return;
  const Eigen::Vector2f g{float(x[1]), float(x[2])};
  const float slope = g.norm();
  if (!(slope > 0.0f)) return;
  const Eigen::Vector2f dir = g / slope;
  float lo = 0, hi = 0;
  for (const Eigen::Vector2f& p : poly.points) {
    const float t = (p - centre).dot(dir);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  // Flat when the face's lightest and darkest ends are less than two 8-bit levels apart:
  // such steps between neighbouring faces do not show, and a gradient costs a PDF shading.
  const float brightest = std::max({base.r, base.g, base.b});
  if (slope * (hi - lo) * brightest * 255.0f < 2.0f) return;
  poly.gradient = true;
  poly.from = centre + lo * dir;
  poly.to = centre + hi * dir;
  poly.from_color = colour(float(x[0]) + slope * lo);
  poly.to_color = colour(float(x[0]) + slope * hi);
}

// Marks the edges of faces[first..] that two of those faces share (by corner positions, so
// also across the parts of a capsule) as inner; the others are the surface's outline.
void markInnerEdges(std::vector<WorldPolygon>& faces, std::size_t first) {
  using Key = std::array<long long, 3>;
  const auto key = [](const Eigen::Vector3f& p) {
    constexpr double q = 1e-5;  // world units: far below a pixel, far above float rounding
    return Key{std::llround(p.x() / q), std::llround(p.y() / q), std::llround(p.z() / q)};
  };
  const auto edgeKey = [&](const WorldPolygon& f, std::size_t i) {
    Key a = key(f.points[i]), b = key(f.points[(i + 1) % f.points.size()]);
    if (b < a) std::swap(a, b);
    return std::make_pair(a, b);
  };
  std::map<std::pair<Key, Key>, int> count;
  for (std::size_t k = first; k < faces.size(); ++k) {
    for (std::size_t i = 0; i < faces[k].points.size(); ++i) ++count[edgeKey(faces[k], i)];
  }
  for (std::size_t k = first; k < faces.size(); ++k) {
    WorldPolygon& f = faces[k];
    f.inner_edge.assign(f.points.size(), 0);
    for (std::size_t i = 0; i < f.points.size(); ++i) f.inner_edge[i] = count[edgeKey(f, i)] > 1;
  }
}

// Whether a face of a unit mesh belongs to the part (Part::keep).
bool kept(const UnitMesh& unit, const Face& face, Part::Keep keep) {
  if (keep == Part::All) return true;
  for (const std::uint32_t k : face.corners) {
    const MeshVertex& v = unit.vertices[k];
    switch (keep) {
      case Part::Side:
        if (std::abs(v.normal[2]) > 0.5f) return false;  // a cap
        break;
      case Part::Upper:
        if (v.position[2] < -1e-6f) return false;
        break;
      case Part::Lower:
        if (v.position[2] > 1e-6f) return false;
        break;
      case Part::All:
        break;
    }
  }
  return true;
}

}  // namespace

float shadeFactor(const DrawList& list, const Eigen::Vector3f& normal, const Eigen::Vector3f& world,
                  bool edge_darkening) {
  const Camera& cam = list.camera;
  const Eigen::Vector3f light = list.light.direction.normalized();
  const float ambient = std::clamp(list.light.ambient, 0.0f, 1.0f);
  const float diffuse = std::max(normal.dot(light), 0.0f);
  float shade = ambient + (1.0f - ambient) * diffuse;
  if (edge_darkening) {
    const Eigen::Vector3f v = cam.projection == Projection::Orthographic
                                  ? Eigen::Vector3f((cam.eye - cam.target).normalized())
                                  : Eigen::Vector3f((cam.eye - world).normalized());
    const float t = smoothstep(0.0f, 0.5f, std::abs(normal.dot(v)));
    shade *= 0.75f + 0.25f * t;
  }
  return shade;
}

Color shadeSurface(const DrawList& list, const Color& color, const Eigen::Vector3f& normal,
                   const Eigen::Vector3f& world, bool edge_darkening) {
  const float shade = shadeFactor(list, normal, world, edge_darkening);
  return {color.r * shade, color.g * shade, color.b * shade, color.a};
}

namespace {

std::vector<ShadedPolygon> shadedSolidsIn(const DrawList& list, const std::vector<Box2>& regions,
                                          SphereFill spheres);

}  // namespace

std::vector<ShadedPolygon> shadedSolids(const DrawList& list, SphereFill spheres) {
  return shadedSolidsIn(
      list, {Box2{-2.0f, -2.0f, float(list.width) + 2.0f, float(list.height) + 2.0f}}, spheres);
}

std::vector<ShadedPolygon> shadedSolids(const DrawList& list, const std::vector<Box2>& regions) {
  return shadedSolidsIn(list, regions, SphereFill::Facets);
}

namespace {

std::vector<ShadedPolygon> shadedSolidsIn(const DrawList& list, const std::vector<Box2>& regions,
                                          SphereFill spheres) {
  std::vector<ShadedPolygon> out;
  if (list.width < 1 || list.height < 1) return out;
  struct Attributes {
    Color color;  // flat colour; for a smooth face the base colour, times its shade
    bool hull = false, opaque = true;
    std::size_t mesh = 0;
    bool smooth = false;
    LinearShade shade;
    std::shared_ptr<const RadialGradient> radial{};
  };
  std::vector<Attributes> attributes;
  std::vector<WorldPolygon> faces;
  const Camera& cam = list.camera;
  const float W = float(list.width), H = float(list.height);
  const Eigen::Matrix4f view = cam.view();
  const Eigen::Matrix4f view_proj = cam.projectionMatrix(W / H) * view;
  const bool ortho = cam.projection == Projection::Orthographic;
  const Eigen::Vector3f view_dir = (cam.eye - cam.target).normalized();
  UnitMeshes units;
  const Projector projector(list);
  std::map<const UnitMesh*, std::vector<Face>> faces_of;
  // The last sphere gradient fitted, without and with edge darkening: the next starts from it.
  std::array<std::shared_ptr<const RadialGradient>, 2> last_gradient{};

  // Appends the faces of `part` that face the eye (or, for hulls, away from it).
  const auto addPart = [&](const Part& part, int detail, std::size_t index, const Mesh& mesh,
                           bool hull) {
    const UnitMesh& unit = units.get(part.unit, detail);
    auto found = faces_of.find(&unit);
    if (found == faces_of.end()) found = faces_of.emplace(&unit, facesOf(unit)).first;
    const Eigen::Matrix3f linear = part.model.topLeftCorner<3, 3>();
    const Eigen::Matrix3f normal_matrix = linear.inverse().transpose();
    const Eigen::Vector3f offset = part.model.topRightCorner<3, 1>();
    // Every vertex once: world position, pixel position, whether it is in front of the eye.
    std::vector<Eigen::Vector3f> world(unit.vertices.size());
    std::vector<Eigen::Vector2f> px(unit.vertices.size());
    std::vector<char> valid(unit.vertices.size());
    // A sphere part with one radial gradient: the pixels its faces towards the eye cover.
    const bool radial =
        spheres == SphereFill::Radial && ortho && !hull && part.unit == Unit::Sphere;
    const std::size_t first_attribute = attributes.size();
    std::vector<Eigen::Vector2f> samples;
    for (std::size_t k = 0; k < unit.vertices.size(); ++k) {
      const float* p = unit.vertices[k].position;
      world[k] = linear * Eigen::Vector3f(p[0], p[1], p[2]) + offset;
      const Eigen::Vector4f clip = view_proj * world[k].homogeneous();
      valid[k] = clip.w() > 1e-6f && clip.allFinite();
      if (valid[k]) {
        const Eigen::Vector2f ndc = clip.head<2>() / clip.w();
        px[k] = {(ndc.x() * 0.5f + 0.5f) * W, (0.5f - ndc.y() * 0.5f) * H};
      }
    }
    for (const Face& face : found->second) {
      const auto& c = face.corners;
      if (!kept(unit, face, part.keep)) continue;
      bool ok = true;
      Eigen::Vector3f centre = Eigen::Vector3f::Zero();
      Eigen::Vector3f smooth = Eigen::Vector3f::Zero();
      Eigen::Vector2f lo = px[c[0]], hi = px[c[0]];
      for (const std::uint32_t k : c) {
        ok = ok && valid[k];
        centre += world[k];
        const float* n = unit.vertices[k].normal;
        smooth += Eigen::Vector3f(n[0], n[1], n[2]);
        lo = lo.cwiseMin(px[k]);
        hi = hi.cwiseMax(px[k]);
      }
      if (!ok) continue;
      const bool seen = std::any_of(regions.begin(), regions.end(), [&](const Box2& r) {
        return hi.x() >= r.x0 && hi.y() >= r.y0 && lo.x() <= r.x1 && lo.y() <= r.y1;
      });
      if (!seen) continue;
      centre /= float(c.size());
      // The plane's outward normal from the corners (Newell's method: robust for the quads
      // with a repeated corner at a sphere's pole).
      Eigen::Vector3f geometric = Eigen::Vector3f::Zero();
      for (std::size_t i = 0; i < c.size(); ++i) {
        geometric += world[c[i]].cross(world[c[(i + 1) % c.size()]]);
      }
      if (!(geometric.squaredNorm() > 0.0f)) continue;
      const Eigen::Vector3f towards_eye = ortho ? view_dir : Eigen::Vector3f(cam.eye - centre);
      // Faces seen edge-on are left out (no area on screen), on the solid and on its hull.
      const float facing = geometric.normalized().dot(towards_eye.normalized());
      if (hull ? !(facing < -1e-6f) : !(facing > 1e-6f)) continue;
      Attributes a;
      a.hull = hull;
      a.opaque = mesh.color.a >= 1.0f;
      a.mesh = index;
      if (hull) {
        a.color = solidOutlineColor(mesh.color, list.background);
        a.color.a = 1.0f;
      } else {
        bool flat = true;
        for (const std::uint32_t k : c)
          flat = flat && sameNormal(unit.vertices[k], unit.vertices[c[0]]);
        if (flat) {
          const Eigen::Vector3f n = (normal_matrix * smooth).normalized();
          a.color = shadeSurface(list, mesh.color, n, centre, mesh.outline);
        } else {
          // The shader's light at each corner, interpolated linearly across the face.
          std::vector<float> shades;
          std::vector<Eigen::Vector3f> corners;
          for (const std::uint32_t k : c) {
            const float* n = unit.vertices[k].normal;
            const Eigen::Vector3f nw =
                (normal_matrix * Eigen::Vector3f(n[0], n[1], n[2])).normalized();
            shades.push_back(shadeFactor(list, nw, world[k], mesh.outline));
            corners.push_back(world[k]);
          }
          a.smooth = true;
          a.shade = LinearShade::fit(corners, shades, geometric.normalized());
          a.color = mesh.color;
        }
        if (a.opaque) a.color.a = 1.0f;
      }
      if (radial) {
        Eigen::Vector2f mid = Eigen::Vector2f::Zero();
        for (const std::uint32_t k : c) {
          samples.push_back(px[k]);
          mid += px[k];
        }
        samples.push_back(mid / float(c.size()));
      }
      WorldPolygon poly;
      poly.points.reserve(c.size());
      for (const std::uint32_t k : c) poly.points.push_back(world[k]);
      poly.tag = attributes.size();
      poly.group = index;  // each solid is convex: its faces and its hull's need no cuts
      poly.layer = hull ? 0 : 1;
      attributes.push_back(a);
      faces.push_back(std::move(poly));
    }
    if (radial && !samples.empty()) {
      // The sphere's disc: its centre and its radius (along the camera's right) in pixels.
      const Eigen::Vector3f centre = offset;
      const float r = linear.col(0).norm();
      const Eigen::Vector3f right = view.block<1, 3>(0, 0).transpose();
      const ScreenPoint c0 = projector.project(centre), c1 = projector.project(centre + r * right);
      ScreenSphere sphere;
      sphere.centre = c0.px;
      sphere.radius = (c1.px - c0.px).norm();
      sphere.light = (view.topLeftCorner<3, 3>() * list.light.direction).normalized();
      sphere.ambient = list.light.ambient;
      sphere.color = mesh.color;
      sphere.edge_darkening = mesh.outline;
      if (c0.valid && c1.valid && sphere.radius > 0.0f) {
        auto& near = last_gradient[sphere.edge_darkening ? 1 : 0];
        const auto gradient = std::make_shared<const RadialGradient>(
            sphereGradient(sphere, samples, nullptr, near.get()));
        near = gradient;
        for (std::size_t k = first_attribute; k < attributes.size(); ++k)
          attributes[k].radial = gradient;
      }
    }
  };

  // Appends the triangles of a loaded mesh (Shape::Triangles) that face the eye, or for its
  // outline hull (the surface grown by `grow` along its vertex normals) those facing away. A
  // convex mesh is one group (its faces towards the eye never overlap); the triangles of any
  // other are ordered among themselves too, each its own group.
  std::size_t next_group = list.meshes.size();
  const auto addTriangles = [&](const Mesh& mesh, std::size_t index, bool hull, float grow) {
    const TriangleMesh& tm = *mesh.triangles;
    const Eigen::Matrix3f R = mesh.pose.linear();
    const Eigen::Matrix3f normal_matrix = R.inverse().transpose();
    std::vector<Eigen::Vector3f> world(tm.positions.size());
    std::vector<Eigen::Vector2f> px(tm.positions.size());
    std::vector<char> valid(tm.positions.size());
    for (std::size_t k = 0; k < tm.positions.size(); ++k) {
      world[k] = mesh.pose * tm.positions[k];
      if (hull) world[k] += grow * (normal_matrix * tm.grow_vectors[k]);
      const Eigen::Vector4f clip = view_proj * world[k].homogeneous();
      valid[k] = clip.w() > 1e-6f && clip.allFinite();
      if (valid[k]) {
        const Eigen::Vector2f ndc = clip.head<2>() / clip.w();
        px[k] = {(ndc.x() * 0.5f + 0.5f) * W, (0.5f - ndc.y() * 0.5f) * H};
      }
    }
    for (std::size_t t = 0; t < tm.triangles.size(); ++t) {
      const auto& c = tm.triangles[t];
      if (!valid[c[0]] || !valid[c[1]] || !valid[c[2]]) continue;
      const Eigen::Vector2f lo = px[c[0]].cwiseMin(px[c[1]]).cwiseMin(px[c[2]]);
      const Eigen::Vector2f hi = px[c[0]].cwiseMax(px[c[1]]).cwiseMax(px[c[2]]);
      const bool seen = std::any_of(regions.begin(), regions.end(), [&](const Box2& r) {
        return hi.x() >= r.x0 && hi.y() >= r.y0 && lo.x() <= r.x1 && lo.y() <= r.y1;
      });
      if (!seen) continue;
      const Eigen::Vector3f geometric =
          (world[c[1]] - world[c[0]]).cross(world[c[2]] - world[c[0]]);
      if (!(geometric.squaredNorm() > 0.0f)) continue;
      const Eigen::Vector3f centre = (world[c[0]] + world[c[1]] + world[c[2]]) / 3.0f;
      const Eigen::Vector3f towards_eye = ortho ? view_dir : Eigen::Vector3f(cam.eye - centre);
      const float facing = geometric.normalized().dot(towards_eye.normalized());
      if (hull ? !(facing < -1e-6f) : !(facing > 1e-6f)) continue;
      Attributes a;
      a.hull = hull;
      a.opaque = mesh.color.a >= 1.0f;
      a.mesh = index;
      if (hull) {
        a.color = solidOutlineColor(mesh.color, list.background);
        a.color.a = 1.0f;
      } else {
        const Eigen::Vector3f* n = &tm.corner_normals[3 * t];
        if ((n[0] - n[1]).cwiseAbs().maxCoeff() < 1e-6f &&
            (n[0] - n[2]).cwiseAbs().maxCoeff() < 1e-6f) {
          a.color = shadeSurface(list, mesh.color, (normal_matrix * n[0]).normalized(), centre,
                                 mesh.outline);
        } else {
          std::vector<float> shades;
          std::vector<Eigen::Vector3f> corners;
          for (std::size_t k = 0; k < 3; ++k) {
            shades.push_back(
                shadeFactor(list, (normal_matrix * n[k]).normalized(), world[c[k]], mesh.outline));
            corners.push_back(world[c[k]]);
          }
          a.smooth = true;
          a.shade = LinearShade::fit(corners, shades, geometric.normalized());
          a.color = mesh.color;
        }
        if (a.opaque) a.color.a = 1.0f;
      }
      WorldPolygon poly;
      poly.points = {world[c[0]], world[c[1]], world[c[2]]};
      poly.tag = attributes.size();
      poly.group = tm.convex ? index : next_group++;
      poly.layer = hull ? 0 : 1;
      attributes.push_back(a);
      faces.push_back(std::move(poly));
    }
  };

  for (std::size_t i = 0; i < list.meshes.size(); ++i) {
    const Mesh& mesh = list.meshes[i];
    if (!isDrawable(mesh)) continue;
    if (mesh.shape == Shape::Triangles) {
      std::size_t first = faces.size();
      addTriangles(mesh, i, false, 0.0f);
      markInnerEdges(faces, first);
      if (mesh.outline && mesh.color.a >= 1.0f) {
        const float grow =
            1.25f * list.scale * cam.worldPerPixel(mesh.pose.translation(), list.height);
        first = faces.size();
        addTriangles(mesh, i, true, grow);
        markInnerEdges(faces, first);
      }
      continue;
    }
    const int detail = solidDetail(mesh, projector);
    std::size_t first = faces.size();
    for (const Part& part : partsOf(mesh, 0.0f)) addPart(part, detail, i, mesh, false);
    markInnerEdges(faces, first);
    if (mesh.outline && mesh.color.a >= 1.0f) {
      const float grow =
          1.25f * list.scale * cam.worldPerPixel(mesh.pose.translation(), list.height);
      first = faces.size();
      for (const Part& part : partsOf(mesh, grow)) addPart(part, detail, i, mesh, true);
      markInnerEdges(faces, first);
    }
  }
  for (WorldPolygon& face : depthOrder(std::move(faces), cam)) {
    const Attributes& a = attributes[face.tag];
    ShadedPolygon poly;
    poly.points.reserve(face.points.size());
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& p : face.points) {
      const Eigen::Vector4f clip = view_proj * p.homogeneous();
      const Eigen::Vector2f ndc = clip.head<2>() / clip.w();
      poly.points.emplace_back((ndc.x() * 0.5f + 0.5f) * W, (0.5f - ndc.y() * 0.5f) * H);
      centre += p;
    }
    poly.depth = -(view * (centre / float(face.points.size())).homogeneous()).z();
    poly.color = a.color;
    if (a.smooth) {
      std::vector<float> shades;
      for (const Eigen::Vector3f& p : face.points) shades.push_back(a.shade(p));
      setGradient(poly, a.color, shades);
    }
    poly.inner_edge = std::move(face.inner_edge);
    poly.hull = a.hull;
    poly.opaque = a.opaque;
    poly.mesh = a.mesh;
    poly.radial = a.radial;
    out.push_back(std::move(poly));
  }
  return out;
}

}  // namespace

}  // namespace kinviz::render
