#pragma once
// The solids a scene draws on its frames (`bodies:` in the scene file, docs/scene-format.md).

#include <Eigen/Core>
#include <array>
#include <string>

namespace kinviz {

using Rgba = std::array<float, 4>;

/// Body shapes of the scene format.
enum class BodyShape { Box, Cylinder, Sphere, Capsule, Cone, Link };

/// The name of a shape as written in scene files ("capsule", ...).
const char* bodyShapeName(BodyShape shape);

/// A solid attached to a frame. Link: a bar from `from` to `to` (frame coordinates) of the
/// given width. Others: the shape of render/draw_list/draw_list.hpp with `size`, placed by (R,
/// offset).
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
};

}  // namespace kinviz
