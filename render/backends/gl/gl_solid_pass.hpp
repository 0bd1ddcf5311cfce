#pragma once
// The GL pass of the shaded solids: the unit meshes (unit_meshes.hpp) at every level of
// detail in one vertex and index buffer, drawn with the mesh shaders
// (render/backends/gl/shaders/mesh_*.glsl): opaque solids with their outline hulls (the back faces
// of each solid grown by 1.25 px, drawn dark behind it), then the translucent ones (stroboscopic
// ghosts) sorted back to front. A loaded mesh (Shape::Triangles) has its own vertex buffer,
// uploaded the first time it is drawn and kept while the pass lives (one per mesh, not per
// frame); its outline hull is its surface grown along its grow vectors by the shader (uGrow).
// The renderer calls it inside its multisampled regions.

#include <array>
#include <cstddef>
#include <memory>
#include <unordered_map>
#include <vector>

#include "render/backends/gl/gl_loader.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/finish/screen_geometry.hpp"
#include "render/solids/unit_meshes.hpp"

namespace kinviz::render {

class GlSolidPass {
 public:
  /// Uploads the unit meshes; takes over `program` (linked from the mesh shaders). The
  /// context of `gl` is current.
  GlSolidPass(const GlFunctions& gl, GLuint program);
  ~GlSolidPass();
  GlSolidPass(const GlSolidPass&) = delete;
  GlSolidPass& operator=(const GlSolidPass&) = delete;
  /// Forgets its GL objects without deleting them (their context is gone with them).
  void abandon();

  /// Draws the opaque solids of `list` and their outline hulls (depth test and write on) and
  /// keeps the translucent ones for drawTranslucent().
  void drawOpaque(const DrawList& list, const Eigen::Matrix4f& gl_view_proj);
  /// Draws the translucent solids back to front, blended, without writing depth.
  void drawTranslucent(const DrawList& list, const Eigen::Matrix4f& gl_view_proj);
  /// Forgets the frame's translucent solids.
  void endFrame() { translucent_.clear(); }

 private:
  struct Range {
    GLsizei count = 0;
    std::size_t offset = 0;  ///< bytes into the index buffer
  };
  struct MeshDraw {
    const Range* range;  ///< the unit mesh
    Eigen::Matrix4f model;
  };
  /// A loaded mesh's buffers: three vertices per triangle (position, corner normal, the
  /// position's grow vector).
  struct TriangleBuffers {
    std::shared_ptr<const TriangleMesh> mesh;  ///< kept alive while its buffers are
    GLuint vao = 0, vbo = 0;
    GLsizei vertices = 0;
  };
  void createMeshes();
  std::vector<MeshDraw> meshParts(const Mesh& mesh, float grow, const Projector& p) const;
  void drawMeshPart(const MeshDraw& part);
  /// Draws a Shape::Triangles solid grown by `grow` world units (0: the solid itself); leaves
  /// the unit meshes' vertex array bound.
  void drawTriangles(const Mesh& mesh, float grow);
  const TriangleBuffers& buffersOf(const std::shared_ptr<const TriangleMesh>& mesh);

  const GlFunctions& gl_;
  GLuint program_ = 0;
  struct {
    GLint model, view_proj, normal_matrix, color, light_dir, ambient, eye, view_dir, ortho, mode,
        grow;
  } mu{};
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  static constexpr std::size_t kDetails = kRoundSegments.size();
  Range box_range_;
  /// Cylinder, sphere, cone, one range per level of detail.
  std::array<std::array<Range, kDetails>, 3> round_ranges_{};
  std::vector<const Mesh*> translucent_;
  std::unordered_map<const TriangleMesh*, TriangleBuffers> triangles_;
};

}  // namespace kinviz::render
