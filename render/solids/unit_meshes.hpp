#pragma once
// Unit meshes for the shaded solids (CPU geometry, uploaded once by the GL renderer).

#include <array>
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

/// Segment counts (around the axis) of the round meshes' levels of detail, coarsest first.
/// Each level doubles the last; a sphere has half as many rings as segments.
inline constexpr std::array<int, 6> kRoundSegments = {12, 24, 48, 96, 192, 384};

/// The level of detail (index into kRoundSegments) for a round solid of `radius_px` pixels:
/// the coarsest whose polygon stays within `tolerance_px` of the circle, i.e. with
/// radius_px * (1 - cos(pi / segments)) <= tolerance_px; the finest when none does. Fewer
/// triangles matter: llvmpipe's multisampled rasterizer pays per triangle.
int roundDetail(float radius_px, float tolerance_px = 0.2f);

/// Cube [-0.5, 0.5]^3 with flat faces.
UnitMesh unitBox();
/// Cylinder of radius 1 along z from -0.5 to 0.5, with caps.
UnitMesh unitCylinder(int segments = 48);
/// Sphere of radius 1.
UnitMesh unitSphere(int rings = 24, int segments = 48);
/// Cone of base radius 1 at z = 0 (with base cap) and apex at z = 1.
UnitMesh unitCone(int segments = 48);

}  // namespace kinviz::render
