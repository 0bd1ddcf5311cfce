#include "kinematics/scene/mesh/triangle_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace kinviz {

namespace {

// Hash of a position's bits, to join equal corners.
struct PositionHash {
  std::size_t operator()(const std::array<float, 3>& p) const {
    std::size_t h = 1469598103934665603ull;
    for (const float v : p) {
      std::uint32_t bits = 0;
      static_assert(sizeof bits == sizeof v);
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h;
  }
};

// The triangles on each edge (the smaller index first).
std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edgeTriangles(
    const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edges;
  for (std::size_t k = 0; k < triangles.size(); ++k)
    for (std::size_t c = 0; c < 3; ++c) {
      const std::uint32_t a = triangles[k][c], b = triangles[k][(c + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back(std::uint32_t(k));
    }
  return edges;
}

// Whether the closed surface is one piece and convex at each edge (the far corner of each
// neighbour on or behind a triangle's plane).
bool isConvex(
    const TriangleMesh& mesh,
    const std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>>& edges) {
  const std::size_t n = mesh.triangles.size();
  std::vector<std::uint32_t> root(n);
  for (std::size_t k = 0; k < n; ++k) root[k] = std::uint32_t(k);
  const auto find = [&](std::uint32_t k) {
    while (root[k] != k) k = root[k] = root[root[k]];
    return k;
  };
  const float eps = 1e-5f * (mesh.hi - mesh.lo).norm();
  for (const auto& [edge, tris] : edges) {
    const std::uint32_t t1 = tris[0], t2 = tris[1];
    root[find(t1)] = find(t2);
    for (const auto& [a, b] : {std::make_pair(t1, t2), std::make_pair(t2, t1)}) {
      const auto& other = mesh.triangles[b];
      for (const std::uint32_t v : other) {
        if (v == edge.first || v == edge.second) continue;
        const Eigen::Vector3f& p = mesh.positions[mesh.triangles[a][0]];
        if (mesh.face_normals[a].dot(mesh.positions[v] - p) > eps) return false;
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k)
    if (find(std::uint32_t(k)) != find(0)) return false;
  return true;
}

}  // namespace

TriangleMesh makeTriangleMesh(std::string file, const std::vector<Eigen::Vector3f>& positions,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  TriangleMesh mesh;
  mesh.file = std::move(file);
  // Join equal positions (an STL file repeats every corner).
  std::unordered_map<std::array<float, 3>, std::uint32_t, PositionHash> index;
  std::vector<std::uint32_t> joined(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Eigen::Vector3f& p = positions[i];
    if (!p.allFinite()) throw std::invalid_argument("a vertex position is not finite");
    const std::array<float, 3> key{p.x() + 0.0f, p.y() + 0.0f, p.z() + 0.0f};  // -0 is 0
    const auto [it, added] = index.try_emplace(key, std::uint32_t(mesh.positions.size()));
    if (added) mesh.positions.push_back(p);
    joined[i] = it->second;
  }
  for (const auto& t : triangles) {
    for (const std::uint32_t k : t)
      if (k >= positions.size())
        throw std::invalid_argument("a triangle's vertex index is out of range");
    const std::array<std::uint32_t, 3> j{joined[t[0]], joined[t[1]], joined[t[2]]};
    if (j[0] == j[1] || j[1] == j[2] || j[0] == j[2]) continue;
    const Eigen::Vector3f n = (mesh.positions[j[1]] - mesh.positions[j[0]])
                                  .cross(mesh.positions[j[2]] - mesh.positions[j[0]]);
    if (!(n.norm() > 0.0f)) continue;
    mesh.triangles.push_back(j);
  }
  if (mesh.triangles.empty()) throw std::invalid_argument("it holds no triangle");
  const auto edges = edgeTriangles(mesh.triangles);
  mesh.closed =
      std::all_of(edges.begin(), edges.end(), [](const auto& e) { return e.second.size() == 2; });
  if (mesh.closed && meshVolume(mesh) < 0.0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);

  // Normals: per face, then per corner within the crease angle, then per position.
  const std::size_t nt = mesh.triangles.size();
  std::vector<Eigen::Vector3f> weighted(nt);  // the face normal times twice the area
  mesh.face_normals.resize(nt);
  std::vector<std::vector<std::uint32_t>> around(mesh.positions.size());
  for (std::size_t k = 0; k < nt; ++k) {
    const auto& t = mesh.triangles[k];
    weighted[k] = (mesh.positions[t[1]] - mesh.positions[t[0]])
                      .cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    mesh.face_normals[k] = weighted[k].normalized();
    for (const std::uint32_t v : t) around[v].push_back(std::uint32_t(k));
  }
  const float crease = std::cos(30.0f * 3.14159265f / 180.0f);
  mesh.corner_normals.resize(3 * nt);
  for (std::size_t k = 0; k < nt; ++k) {
    for (std::size_t c = 0; c < 3; ++c) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (const std::uint32_t o : around[mesh.triangles[k][c]])
        if (mesh.face_normals[o].dot(mesh.face_normals[k]) >= crease) sum += weighted[o];
      mesh.corner_normals[3 * k + c] = sum.norm() > 0.0f ? sum.normalized() : mesh.face_normals[k];
    }
  }
  mesh.grow_vectors.resize(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (const std::uint32_t o : around[v]) sum += mesh.face_normals[o];
    if (!(sum.norm() > 1e-6f)) {
      mesh.grow_vectors[v].setZero();
      continue;
    }
    const Eigen::Vector3f n = sum.normalized();
    float least = 1.0f;
    for (const std::uint32_t o : around[v]) least = std::min(least, n.dot(mesh.face_normals[o]));
    mesh.grow_vectors[v] = n / std::max(least, 0.25f);
  }
  mesh.lo = mesh.hi = mesh.positions[mesh.triangles[0][0]];
  for (const auto& t : mesh.triangles)
    for (const std::uint32_t v : t) {
      mesh.lo = mesh.lo.cwiseMin(mesh.positions[v]);
      mesh.hi = mesh.hi.cwiseMax(mesh.positions[v]);
    }
  mesh.convex = mesh.closed && isConvex(mesh, edges);
  // Support points along the directions (i, j, k) in {-2..2}^3 that are not multiples of others.
  std::vector<Eigen::Vector3f> directions;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int k = -2; k <= 2; ++k) {
        const Eigen::Vector3f d = Eigen::Vector3f(float(i), float(j), float(k));
        if (d.isZero()) continue;
        const Eigen::Vector3f u = d.normalized();
        if (std::none_of(directions.begin(), directions.end(),
                         [&](const Eigen::Vector3f& e) { return u.dot(e) > 1.0f - 1e-6f; }))
          directions.push_back(u);
      }
  std::vector<std::uint32_t> best(directions.size(), mesh.triangles[0][0]);
  std::vector<char> used(mesh.positions.size(), 0);
  for (const auto& t : mesh.triangles)
    for (const std::uint32_t v : t) used[v] = 1;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if (!used[v]) continue;
    for (std::size_t d = 0; d < directions.size(); ++d)
      if (mesh.positions[v].dot(directions[d]) > mesh.positions[best[d]].dot(directions[d]))
        best[d] = std::uint32_t(v);
  }
  std::sort(best.begin(), best.end());
  best.erase(std::unique(best.begin(), best.end()), best.end());
  for (const std::uint32_t v : best) mesh.support_points.push_back(mesh.positions[v]);
  return mesh;
}

double meshVolume(const TriangleMesh& mesh) {
  if (!mesh.closed) return 0.0;
  double v = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.positions[t[0]].cast<double>(),
                          b = mesh.positions[t[1]].cast<double>(),
                          c = mesh.positions[t[2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

void meshInertia(const TriangleMesh& mesh, double m, Eigen::Vector3d& centre, Eigen::Matrix3d& I) {
  const double volume = meshVolume(mesh);
  if (!(volume > 0.0)) {  // open: the bounding box's
    const Eigen::Vector3d s = (mesh.hi - mesh.lo).cast<double>();
    centre = 0.5 * (mesh.lo + mesh.hi).cast<double>();
    const Eigen::Vector3d s2 = s.cwiseProduct(s);
    I = (m / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()))
            .asDiagonal();
    return;
  }
  // Each triangle with the origin is a tetrahedron of signed volume det/6; its second moment
  // sum x x^T dV is det/120 (a a^T + b b^T + c c^T + s s^T), s = a + b + c.
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.positions[t[0]].cast<double>(),
                          b = mesh.positions[t[1]].cast<double>(),
                          c = mesh.positions[t[2]].cast<double>();
    const double det = a.dot(b.cross(c));
    const Eigen::Vector3d s = a + b + c;
    C += det / 120.0 *
         (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    first += det / 24.0 * s;
  }
  centre = first / volume;
  const double density = m / volume;
  const Eigen::Matrix3d Cc = density * (C - volume * centre * centre.transpose());
  I = Cc.trace() * Eigen::Matrix3d::Identity() - Cc;
}

}  // namespace kinviz
