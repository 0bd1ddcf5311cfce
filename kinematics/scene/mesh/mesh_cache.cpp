#include "kinematics/scene/mesh/mesh_cache.hpp"

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

namespace kinviz {

namespace {

struct Cache {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const MeshSurface>> surfaces;  ///< by canonical path
  std::map<std::tuple<std::string, double, double, double>, std::shared_ptr<const TriangleMesh>>
      meshes;
};

Cache& cache() {
  static Cache c;
  return c;
}

}  // namespace

std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path,
                                             const Eigen::Vector3d& scale) {
  if (!scale.allFinite() || scale.cwiseAbs().minCoeff() == 0.0)
    throw MeshError(path, "the mesh scale must be finite and not zero");
  std::error_code ec;
  std::string key = std::filesystem::weakly_canonical(path, ec).string();
  if (ec || key.empty()) key = path;
  Cache& c = cache();
  const std::lock_guard lock(c.mutex);
  const auto mesh_key = std::make_tuple(key, scale.x(), scale.y(), scale.z());
  if (const auto found = c.meshes.find(mesh_key); found != c.meshes.end()) return found->second;
  auto& surface = c.surfaces[key];
  if (!surface) {
    try {
      surface = std::make_shared<const MeshSurface>(readMeshFile(path));
    } catch (...) {
      c.surfaces.erase(key);
      throw;
    }
  }
  std::vector<Eigen::Vector3f> positions = surface->positions;
  const Eigen::Vector3f s = scale.cast<float>();
  for (Eigen::Vector3f& p : positions) p = p.cwiseProduct(s);
  std::vector<std::array<std::uint32_t, 3>> triangles = surface->triangles;
  if (s.prod() < 0.0f)  // mirrored: keep the triangles counter-clockwise from outside
    for (auto& t : triangles) std::swap(t[1], t[2]);
  try {
    auto mesh = std::make_shared<const TriangleMesh>(makeTriangleMesh(path, positions, triangles));
    c.meshes.emplace(mesh_key, mesh);
    return mesh;
  } catch (const std::invalid_argument& e) {
    throw MeshError(path, std::string("the mesh cannot be drawn: ") + e.what());
  }
}

}  // namespace kinviz
