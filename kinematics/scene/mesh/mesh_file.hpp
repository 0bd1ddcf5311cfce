#pragma once
// Reading a mesh file through assimp: STL (binary and ASCII), OBJ and COLLADA (.dae), the
// formats robot descriptions use. The result is in metres with Z up: a COLLADA file's
// <unit meter=...> and <up_axis> are read from the file itself and applied by kinviz, whatever
// the assimp version does with them (assimp is told to leave the up axis alone, and the root
// node's transform it makes from them is replaced); STL and OBJ have no unit and are taken as
// metres, Z up. Uncached: mesh_cache.hpp's loadMesh is what the scene readers call.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "kinematics/multibody/scene_error.hpp"
#include "kinematics/scene/mesh/triangle_mesh.hpp"

namespace kinviz {

/// A mesh file that cannot be used: missing, unreadable, empty, over the size limit. file() is
/// the mesh file, line and column 1; message() says what is wrong, for a caller that knows the
/// place in its own file (a scene key, a URDF element) to throw again there.
class MeshError : public SceneError {
 public:
  MeshError(const std::string& file, const std::string& message)
      : SceneError(file, 1, 1, message) {}
};

/// The triangles of a mesh file as read: every mesh of the file placed by its nodes, in metres
/// with Z up; corners not yet joined (makeTriangleMesh does that).
struct MeshSurface {
  std::vector<Eigen::Vector3f> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// The surface in the file at `path` (.stl, .obj or .dae, any case). Throws MeshError: no such
/// file, not a regular file, more than kMaxMeshFileBytes, another format, a file assimp cannot
/// read (its message), no triangle, more than kMaxMeshTriangles.
MeshSurface readMeshFile(const std::string& path);

}  // namespace kinviz
