#pragma once
// The solids a scene draws on its frames (`bodies:` in the scene file, docs/scene-format.md).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

namespace kinviz {

using Rgba = std::array<float, 4>;

struct TriangleMesh;  // kinematics/scene/mesh/triangle_mesh.hpp

/// Body shapes of the scene format.
enum class BodyShape { Box, Cylinder, Sphere, Capsule, Cone, Link, Mesh };

/// The name of a shape as written in scene files ("capsule", ...).
const char* bodyShapeName(BodyShape shape);

/// A solid attached to a frame. Link: a bar from `from` to `to` (frame coordinates) of the
/// given width. Mesh: the triangles of `mesh` (a file loaded by kinematics/scene/mesh/
/// mesh_cache.hpp, its scale already applied; `size` holds that scale, for messages only), placed
/// by (R, offset). Others: the shape of render/draw_list/draw_list.hpp with `size`, placed by
/// (R, offset).
struct BodySpec {
  std::string name;
  int frame = 0;
  BodyShape shape = BodyShape::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::UnitX();
  double width = 0.08;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Rgba color{0.36f, 0.55f, 0.85f, 1.0f};
  std::shared_ptr<const TriangleMesh> mesh{};  ///< Mesh: shared by the bodies of one file+scale
  std::string mesh_file{};                     ///< Mesh: the file as the scene named it
};

}  // namespace kinviz
