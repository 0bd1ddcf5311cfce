// The bodies' mesh shape (`shape: mesh`, docs/scene-format.md): the file relative to the scene
// file's folder, the scale, and the mesh's errors at the scene key that named it.
#include "kinematics/scene/scene_bodies.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "kinematics/scene/mesh/triangle_mesh.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_builder.hpp"
#include "kinematics/scene/scene_yaml.hpp"

namespace kinviz {
namespace {

namespace fs = std::filesystem;

// A scene file in tests/scenes/ (so that its meshes are ../../assets/robots/meshes/).
std::string sceneSource() {
  return (fs::path(KINVIZ_SOURCE_DIR) / "tests" / "scenes" / "test.yaml").string();
}

Scene build(const std::string& bodies) {
  return buildScene(
      readSceneYaml("name: m\nframes:\n  - {name: B}\nbodies:\n" + bodies, sceneSource()));
}

TEST(SceneBodies, MeshFileRelativeToTheSceneWithItsScale) {
  const Scene s = build(
      "  - {frame: B, shape: mesh, file: ../../assets/robots/meshes/tube.stl, scale: 0.2}\n"
      "  - {frame: B, shape: mesh, file: ../../assets/robots/meshes/tube.stl, scale: [0.2, 0.2, "
      "0.2], position: [1, 0, 0]}\n"
      "  - {frame: B, shape: mesh, file: ../../assets/robots/meshes/wheel.dae}\n");
  ASSERT_EQ(s.bodies.size(), 3u);
  EXPECT_EQ(s.bodies[0].shape, BodyShape::Mesh);
  ASSERT_TRUE(s.bodies[0].mesh);
  EXPECT_EQ(s.bodies[0].mesh.get(), s.bodies[1].mesh.get());  // one file and scale, one mesh
  EXPECT_NEAR(s.bodies[0].mesh->hi.z(), 0.2f, 1e-6f);
  EXPECT_EQ(s.bodies[0].size, Eigen::Vector3d::Constant(0.2));
  EXPECT_EQ(s.bodies[1].offset, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(s.bodies[2].mesh_file, "../../assets/robots/meshes/wheel.dae");
  EXPECT_NEAR(s.bodies[2].mesh->hi.x(), 0.5f, 1e-4f);
}

TEST(SceneBodies, MeshErrorsAreAtTheKeyThatNamedTheFile) {
  const auto expectError = [](const std::string& bodies, int line, int column,
                              const std::string& part) {
    try {
      build(bodies);
      ADD_FAILURE() << "no SceneError for\n" << bodies;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.file(), sceneSource()) << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.column(), column) << e.what();
      EXPECT_NE(e.message().find(part), std::string::npos)
          << "'" << part << "' not in " << e.what();
    }
  };
  expectError("  - {frame: B, shape: mesh, file: meshes/none.stl}\n", 5, 35,
              "body 'B' mesh '" +
                  (fs::path(sceneSource()).parent_path() / "meshes/none.stl").string() +
                  "': no such mesh file");
  expectError("  - {frame: B, shape: mesh}\n", 5, 5, "needs the key 'file'");
  expectError("  - {frame: B, shape: box, file: a.stl}\n", 5, 34,
              "body 'B' is a box: 'file' is a key of shape: mesh");
  expectError("  - {frame: B, shape: mesh, file: a.stl, scale: [1, 2]}\n", 5, 49,
              "scale must be a number or [sx, sy, sz]");
  expectError(
      "  - {frame: B, shape: mesh, file: ../../assets/robots/meshes/tube.stl, scale: [1, 0, 1]}\n",
      5, 79, "scale must not be zero");
}

}  // namespace
}  // namespace kinviz
