#pragma once
// A solid's surface as triangles, loaded from a mesh file (mesh_file.hpp) and shared, immutable,
// by every body drawn with the same file and scale (mesh_cache.hpp). In metres, Z up, in the
// coordinates the file gives (after its unit, up axis and the scale), placed by the body's
// rotation and position like the built-in shapes.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace kinviz {

/// The most triangles one mesh file may hold (docs/limits.md).
inline constexpr std::size_t kMaxMeshTriangles = 500000;
/// The largest mesh file read, in bytes (docs/limits.md): checked before it is parsed.
inline constexpr std::uintmax_t kMaxMeshFileBytes = 64u << 20;

/// Triangles over shared corners, counter-clockwise seen from outside; no degenerate triangle;
/// at least one triangle. Built only by makeTriangleMesh.
struct TriangleMesh {
  std::string file;                                     ///< the file it came from, for messages
  std::vector<Eigen::Vector3f> positions;               ///< the corners (metres)
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into positions
  std::vector<Eigen::Vector3f> face_normals;            ///< per triangle, unit, outward
  /// Three per triangle (3 k .. 3 k + 2 for triangle k): the shading normal at each corner, the
  /// area-weighted mean of the normals of the triangles round that corner within 30 degrees of
  /// the triangle's own (smooth over a curved surface, a crease at a sharp edge).
  std::vector<Eigen::Vector3f> corner_normals;
  /// Per position: how an outline hull grown by g moves it, g times this vector: along the
  /// mean of the normals round it, long enough that every triangle round it moves out by at
  /// least g (a cube's corner by g sqrt 3), at most 4; one per position, so that the grown
  /// surface stays closed.
  std::vector<Eigen::Vector3f> grow_vectors;
  Eigen::Vector3f lo{0, 0, 0}, hi{0, 0, 0};  ///< the bounding box of the positions
  /// The positions farthest along 98 directions round the sphere (each once): their convex
  /// hull is within a few per cent of the mesh's, for framing and the labels' keep-off.
  std::vector<Eigen::Vector3f> support_points;
  bool closed = false;  ///< every edge shared by exactly two triangles (a solid's surface)
  /// Closed, one piece, and convex at every edge: the surface of a convex solid, whose faces
  /// towards the eye never overlap (the vector path draws them in any order).
  bool convex = false;
};

/// The mesh of `triangles` over `positions`: equal positions joined, degenerate triangles (zero
/// area) dropped, turned outward when the surface is closed and encloses a negative volume, and
/// the normals and bounds computed. Throws std::invalid_argument when no triangle is left or an
/// index or a position is not valid (the caller words the error).
TriangleMesh makeTriangleMesh(std::string file, const std::vector<Eigen::Vector3f>& positions,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles);

/// The volume a closed mesh encloses (m^3; divergence theorem), 0 for an open one.
double meshVolume(const TriangleMesh& mesh);

/// The centre of mass and the inertia about it (mesh coordinates) of the solid a closed mesh
/// encloses, of uniform density and total mass m; for an open mesh, those of its bounding box.
void meshInertia(const TriangleMesh& mesh, double m, Eigen::Vector3d& centre, Eigen::Matrix3d& I);

}  // namespace kinviz
