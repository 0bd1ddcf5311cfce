// The mesh loader on the test robots' meshes (assets/robots/meshes/, tools/gen-robot-meshes):
// every format in metres with Z up (COLLADA's millimetres and Y up applied), the cache, the
// scale, and each file that cannot be used refused with the file and the reason.
#include "kinematics/scene/mesh/mesh_cache.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "kinematics/scene/mesh/mesh_file.hpp"
#include "kinematics/scene/mesh/triangle_mesh.hpp"

namespace kinviz {
namespace {

namespace fs = std::filesystem;

std::string meshPath(const std::string& name) {
  return (fs::path(KINVIZ_SOURCE_DIR) / "assets" / "robots" / "meshes" / name).string();
}

void expectBounds(const TriangleMesh& m, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                  float tol) {
  EXPECT_LT((m.lo - lo).cwiseAbs().maxCoeff(), tol) << m.file << " lo " << m.lo.transpose();
  EXPECT_LT((m.hi - hi).cwiseAbs().maxCoeff(), tol) << m.file << " hi " << m.hi.transpose();
}

// The message of the MeshError `f` throws.
template <typename F>
std::string meshError(F f) {
  try {
    f();
  } catch (const MeshError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MeshCache, LoadsTheTestRobotsMeshesInMetresWithZUp) {
  const auto housing = loadMesh(meshPath("housing.stl"));  // binary STL
  EXPECT_EQ(housing->triangles.size(), 7920u);
  EXPECT_TRUE(housing->closed);
  EXPECT_TRUE(housing->convex);
  expectBounds(*housing, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, 1e-5f);
  const auto tube = loadMesh(meshPath("tube.stl"));  // ASCII STL
  EXPECT_EQ(tube->triangles.size(), 256u);
  expectBounds(*tube, {-0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 1.0f}, 1e-5f);
  const auto finger = loadMesh(meshPath("finger.obj"));  // OBJ quads, triangulated
  EXPECT_EQ(finger->triangles.size(), 20u);
  EXPECT_TRUE(finger->convex);
  expectBounds(*finger, {-0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 1.0f}, 1e-6f);
  // COLLADA in millimetres with Y up: a wheel of diameter 1 m, 0.25 m wide, its axle z.
  const auto wheel = loadMesh(meshPath("wheel.dae"));
  expectBounds(*wheel, {-0.5f, -0.5f, -0.125f}, {0.5f, 0.5f, 0.125f}, 1e-4f);
  EXPECT_TRUE(wheel->closed);
  // Outward: every closed mesh encloses a positive volume, near its solid's.
  EXPECT_NEAR(meshVolume(*tube), 0.5 * 64 * 0.25 * std::sin(2 * 3.14159265358979 / 64), 1e-6);
  EXPECT_NEAR(meshVolume(*wheel), 3.14159265 * 0.25 * 0.25, 0.01);
  for (const auto& m : {housing, tube, finger, wheel})
    for (std::size_t k = 0; k < m->triangles.size(); ++k) {
      const Eigen::Vector3f c =
          (m->positions[m->triangles[k][0]] + m->positions[m->triangles[k][1]] +
           m->positions[m->triangles[k][2]]) /
          3.0f;
      const Eigen::Vector3f mid = 0.5f * (m->lo + m->hi);
      ASSERT_GT(m->face_normals[k].dot(c - mid), -1e-6f) << m->file << " triangle " << k;
    }
}

TEST(MeshCache, ParsesAFileOnceAndSharesEachScale) {
  const auto a = loadMesh(meshPath("tube.stl"), Eigen::Vector3d(0.1, 0.1, 2.0));
  const auto b = loadMesh(meshPath("../meshes/tube.stl"), Eigen::Vector3d(0.1, 0.1, 2.0));
  EXPECT_EQ(a.get(), b.get());
  expectBounds(*a, {-0.05f, -0.05f, 0.0f}, {0.05f, 0.05f, 2.0f}, 1e-6f);
  const auto mirrored = loadMesh(meshPath("tube.stl"), Eigen::Vector3d(-1, 1, 1));
  EXPECT_NE(mirrored.get(), a.get());
  EXPECT_GT(meshVolume(*mirrored), 0.0);  // still outward
}

TEST(MeshCache, InertiaOfAClosedMeshIsItsSolids) {
  // A box 1 x 2 x 3 of 12 triangles.
  std::vector<Eigen::Vector3f> p;
  for (int c = 0; c < 8; ++c)
    p.emplace_back(c & 1 ? 0.5f : -0.5f, c & 2 ? 1.0f : -1.0f, c & 4 ? 2.5f : -0.5f);
  const std::vector<std::array<std::uint32_t, 3>> t = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                                       {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                                                       {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  const TriangleMesh box = makeTriangleMesh("box", p, t);
  EXPECT_TRUE(box.convex);
  EXPECT_NEAR(meshVolume(box), 6.0, 1e-12);
  Eigen::Vector3d c;
  Eigen::Matrix3d I;
  meshInertia(box, 12.0, c, I);
  EXPECT_LT((c - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  const Eigen::Matrix3d expected = Eigen::Vector3d(4 + 9, 1 + 9, 1 + 4).asDiagonal();
  EXPECT_LT((I - expected).norm(), 1e-9) << I;
  // The same box given inside out is turned outward.
  std::vector<std::array<std::uint32_t, 3>> flipped = t;
  for (auto& f : flipped) std::swap(f[1], f[2]);
  EXPECT_NEAR(meshVolume(makeTriangleMesh("box", p, flipped)), 6.0, 1e-12);
}

TEST(MeshCache, RefusesFilesItCannotUseNamingThem) {
  const fs::path dir =
      fs::temp_directory_path() / ("kinviz_mesh_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return (dir / name).string();
  };
  EXPECT_NE(meshError([&] {
              loadMesh((dir / "nope.stl").string());
            }).find("nope.stl:1:1: no such mesh file"),
            std::string::npos);
  EXPECT_NE(
      meshError([&] { loadMesh(write("a.ply", "ply\n")); }).find("unknown mesh format '.ply'"),
      std::string::npos);
  EXPECT_NE(meshError([&] { loadMesh(write("empty.stl", "")); }).find("empty.stl:1:1: "),
            std::string::npos);
  EXPECT_NE(meshError([&] {
              loadMesh(write("junk.obj", "this is not a mesh\n"));
            }).find("junk.obj:1:1: "),
            std::string::npos);
  EXPECT_NE(meshError([&] {
              loadMesh(write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"));
            }).find("no triangle"),
            std::string::npos);
  EXPECT_NE(
      meshError([&] { loadMesh(meshPath("tube.stl"), Eigen::Vector3d(1, 0, 1)); }).find("not zero"),
      std::string::npos);
  // Over the size limit, refused before it is read (a sparse file).
  const fs::path big = dir / "big.stl";
  std::ofstream(big).put('x');
  fs::resize_file(big, kMaxMeshFileBytes + 1);
  EXPECT_NE(
      meshError([&] { loadMesh(big.string()); }).find("more than 64 MiB (see docs/limits.md)"),
      std::string::npos);
  fs::remove_all(dir);
}

TEST(MeshCache, RefusesAMeshOverTheTriangleLimit) {
  // A binary STL of kMaxMeshTriangles + 1 small triangles.
  const fs::path path =
      fs::temp_directory_path() / ("kinviz_big_mesh_" + std::to_string(::getpid()) + ".stl");
  {
    std::ofstream out(path, std::ios::binary);
    const std::string header(80, ' ');
    out.write(header.data(), 80);
    const std::uint32_t n = std::uint32_t(kMaxMeshTriangles + 1);
    out.write(reinterpret_cast<const char*>(&n), 4);
    std::vector<char> record(50, 0);
    for (std::uint32_t k = 0; k < n; ++k) {
      const float v[12] = {0, 0, 1, float(k), 0, 0, float(k) + 1, 0, 0, float(k), 1, 0};
      std::memcpy(record.data(), v, sizeof v);
      out.write(record.data(), 50);
    }
  }
  EXPECT_NE(meshError([&] { loadMesh(path.string()); }).find("triangles, more than 500000"),
            std::string::npos);
  fs::remove(path);
}

}  // namespace
}  // namespace kinviz
