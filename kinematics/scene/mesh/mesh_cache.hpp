#pragma once
// The meshes of one process: each mesh file read once (mesh_file.hpp), each (file, scale) built
// once and shared, immutable, by every body that draws it. What the scene readers (YAML bodies,
// URDF visuals) call with a path they have resolved themselves.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "kinematics/scene/mesh/mesh_file.hpp"
#include "kinematics/scene/mesh/triangle_mesh.hpp"

namespace kinviz {

/// The mesh of the file at `path` (.stl, .obj, .dae) in metres, Z up, each coordinate multiplied
/// by `scale` (a negative component mirrors it; zero is refused). The same file is parsed once
/// per process (looked up by its canonical path), the same file and scale give the same pointer.
/// Thread-safe. Throws MeshError (mesh_file.hpp): its message() says what is wrong with the file,
/// for the caller to throw again at the place that named it.
std::shared_ptr<const TriangleMesh> loadMesh(
    const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace kinviz
