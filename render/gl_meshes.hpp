#pragma once
// Unit meshes for the shaded solids (CPU geometry, uploaded once by the GL renderer).

#include <cstdint>
#include <vector>

namespace kinviz::render {

/// Position and outward unit normal.
struct MeshVertex {
  float position[3];
  float normal[3];
};

/// Indexed triangles, counter-clockwise seen from outside.
struct UnitMesh {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;
};

/// Cube [-0.5, 0.5]^3 with flat faces.
UnitMesh unitBox();
/// Cylinder of radius 1 along z from -0.5 to 0.5, with caps.
UnitMesh unitCylinder(int segments = 48);
/// Sphere of radius 1.
UnitMesh unitSphere(int rings = 24, int segments = 48);
/// Cone of base radius 1 at z = 0 (with base cap) and apex at z = 1.
UnitMesh unitCone(int segments = 48);

}  // namespace kinviz::render
