#include "render/backends/gl/gl_solid_pass.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "kinematics/scene/mesh/triangle_mesh.hpp"
#include "render/finish/msaa_regions.hpp"
#include "render/solids/solid_outline.hpp"

namespace kinviz::render {

GlSolidPass::GlSolidPass(const GlFunctions& gl, GLuint program) : gl_(gl), program_(program) {
  const auto m = [&](const char* n) { return gl_.GetUniformLocation(program_, n); };
  mu = {m("uModel"), m("uViewProj"), m("uNormalMatrix"), m("uColor"), m("uLightDir"), m("uAmbient"),
        m("uEye"),   m("uViewDir"),  m("uOrtho"),        m("uMode"),  m("uGrow")};
  createMeshes();
}

GlSolidPass::~GlSolidPass() {
  if (program_ == 0) return;  // abandoned
  gl_.DeleteProgram(program_);
  gl_.DeleteVertexArrays(1, &vao_);
  const GLuint buffers[] = {vbo_, ibo_};
  gl_.DeleteBuffers(2, buffers);
  for (const auto& [key, t] : triangles_) {
    gl_.DeleteVertexArrays(1, &t.vao);
    gl_.DeleteBuffers(1, &t.vbo);
  }
}

void GlSolidPass::abandon() {
  program_ = vao_ = vbo_ = ibo_ = 0;
  triangles_.clear();
}

const GlSolidPass::TriangleBuffers& GlSolidPass::buffersOf(
    const std::shared_ptr<const TriangleMesh>& mesh) {
  auto found = triangles_.find(mesh.get());
  if (found != triangles_.end()) return found->second;
  struct Vertex {
    float position[3], normal[3], grow[3];
  };
  std::vector<Vertex> vertices;
  vertices.reserve(3 * mesh->triangles.size());
  for (std::size_t k = 0; k < mesh->triangles.size(); ++k)
    for (std::size_t c = 0; c < 3; ++c) {
      const std::uint32_t v = mesh->triangles[k][c];
      const Eigen::Vector3f& p = mesh->positions[v];
      const Eigen::Vector3f& n = mesh->corner_normals[3 * k + c];
      const Eigen::Vector3f& g = mesh->grow_vectors[v];
      vertices.push_back({{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}, {g.x(), g.y(), g.z()}});
    }
  TriangleBuffers t;
  t.mesh = mesh;
  t.vertices = GLsizei(vertices.size());
  gl_.GenVertexArrays(1, &t.vao);
  gl_.BindVertexArray(t.vao);
  gl_.GenBuffers(1, &t.vbo);
  gl_.BindBuffer(GL_ARRAY_BUFFER, t.vbo);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(),
                 GL_STATIC_DRAW);
  gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
  gl_.EnableVertexAttribArray(0);
  gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, normal)));
  gl_.EnableVertexAttribArray(1);
  gl_.VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, grow)));
  gl_.EnableVertexAttribArray(2);
  gl_.BindVertexArray(vao_);
  return triangles_.emplace(mesh.get(), std::move(t)).first->second;
}

void GlSolidPass::drawTriangles(const Mesh& mesh, float grow) {
  const TriangleBuffers& t = buffersOf(mesh.triangles);
  const Eigen::Matrix4f model = mesh.pose.matrix();
  const Eigen::Matrix3f normal = model.topLeftCorner<3, 3>().inverse().transpose();
  gl_.BindVertexArray(t.vao);
  gl_.UniformMatrix4fv(mu.model, 1, GL_FALSE, model.data());
  gl_.UniformMatrix3fv(mu.normal_matrix, 1, GL_FALSE, normal.data());
  gl_.Uniform1f(mu.grow, grow);
  gl_.DrawArrays(GL_TRIANGLES, 0, t.vertices);
  gl_.Uniform1f(mu.grow, 0.0f);
  gl_.BindVertexArray(vao_);
}

void GlSolidPass::createMeshes() {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;
  const auto add = [&](const UnitMesh& mesh, Range& range) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    range = {GLsizei(mesh.indices.size()), indices.size() * sizeof(std::uint32_t)};
    vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    for (const std::uint32_t k : mesh.indices) indices.push_back(base + k);
  };
  add(unitBox(), box_range_);
  for (std::size_t d = 0; d < kDetails; ++d) {
    const int n = kRoundSegments[d];
    add(unitCylinder(n), round_ranges_[0][d]);
    add(unitSphere(n / 2, n), round_ranges_[1][d]);
    add(unitCone(n), round_ranges_[2][d]);
  }
  gl_.GenVertexArrays(1, &vao_);
  gl_.BindVertexArray(vao_);
  gl_.GenBuffers(1, &vbo_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(MeshVertex)), vertices.data(),
                 GL_STATIC_DRAW);
  gl_.GenBuffers(1, &ibo_);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)),
                 indices.data(), GL_STATIC_DRAW);
  gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), nullptr);
  gl_.EnableVertexAttribArray(0);
  gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                          reinterpret_cast<const void*>(offsetof(MeshVertex, normal)));
  gl_.EnableVertexAttribArray(1);
  gl_.BindVertexArray(0);
}

// The unit-mesh draws that make up one solid (screen_geometry.hpp), grown by `grow` world
// units (outline hull), with round parts at the solid's level of detail.
std::vector<GlSolidPass::MeshDraw> GlSolidPass::meshParts(const Mesh& mesh, float grow,
                                                          const Projector& p) const {
  const std::size_t detail = std::size_t(solidDetail(mesh, p));
  std::vector<MeshDraw> out;
  for (const SolidPart& part : solidParts(mesh, grow)) {
    const Range* range =
        part.unit == SolidPart::Box ? &box_range_ : &round_ranges_[part.unit - 1][detail];
    out.push_back({range, part.model});
  }
  return out;
}

void GlSolidPass::drawMeshPart(const MeshDraw& part) {
  const Eigen::Matrix3f normal = part.model.topLeftCorner<3, 3>().inverse().transpose();
  gl_.UniformMatrix4fv(mu.model, 1, GL_FALSE, part.model.data());
  gl_.UniformMatrix3fv(mu.normal_matrix, 1, GL_FALSE, normal.data());
  gl_.DrawElements(GL_TRIANGLES, part.range->count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(part.range->offset));
}

void GlSolidPass::drawOpaque(const DrawList& list, const Eigen::Matrix4f& gl_view_proj) {
  const float scale = list.scale;
  const int height = list.height;
  const Projector projector(list);
  std::vector<const Mesh*> opaque, translucent;
  for (const Mesh& m : list.meshes) {
    if (!isDrawable(m)) continue;
    (m.color.a >= 1.0f ? opaque : translucent).push_back(&m);
  }
  if (opaque.empty() && translucent.empty()) return;
  const Camera& cam = list.camera;
  gl_.UseProgram(program_);
  gl_.BindVertexArray(vao_);
  gl_.UniformMatrix4fv(mu.view_proj, 1, GL_FALSE, gl_view_proj.data());
  const Eigen::Vector3f light = list.light.direction.normalized();
  gl_.Uniform3f(mu.light_dir, light.x(), light.y(), light.z());
  gl_.Uniform1f(mu.ambient, std::clamp(list.light.ambient, 0.0f, 1.0f));
  gl_.Uniform3f(mu.eye, cam.eye.x(), cam.eye.y(), cam.eye.z());
  const Eigen::Vector3f view_dir = (cam.eye - cam.target).normalized();
  gl_.Uniform3f(mu.view_dir, view_dir.x(), view_dir.y(), view_dir.z());
  gl_.Uniform1i(mu.ortho, cam.projection == Projection::Orthographic ? 1 : 0);
  gl_.Uniform1f(mu.grow, 0.0f);

  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.Enable(GL_CULL_FACE);
  // The y flip (rows top-down) mirrors the picture, so outward faces wind clockwise.
  gl_.FrontFace(GL_CW);
  gl_.DepthMask(GL_TRUE);
  gl_.Disable(GL_BLEND);
  for (const Mesh* m : opaque) {
    gl_.Uniform4f(mu.color, m->color.r, m->color.g, m->color.b, 1.0f);
    gl_.Uniform1i(mu.mode, m->outline ? 1 : 0);
    gl_.CullFace(GL_BACK);
    if (m->shape == Shape::Triangles) drawTriangles(*m, 0.0f);
    for (const MeshDraw& part : meshParts(*m, 0.0f, projector)) drawMeshPart(part);
  }
  // Outline hulls: the back faces of each solid grown by the outline width, drawn behind it.
  gl_.CullFace(GL_FRONT);
  gl_.Uniform1i(mu.mode, 2);
  for (const Mesh* m : opaque) {
    if (!m->outline) continue;
    const Eigen::Vector3f centre = m->pose.translation();
    const float grow = 1.25f * scale * cam.worldPerPixel(centre, height);
    const Color dark = solidOutlineColor(m->color, list.background);
    gl_.Uniform4f(mu.color, dark.r, dark.g, dark.b, 1.0f);
    if (m->shape == Shape::Triangles) drawTriangles(*m, grow);
    for (const MeshDraw& part : meshParts(*m, grow, projector)) drawMeshPart(part);
  }
  gl_.CullFace(GL_BACK);
  translucent_ = std::move(translucent);
}

void GlSolidPass::drawTranslucent(const DrawList& list, const Eigen::Matrix4f& gl_view_proj) {
  if (translucent_.empty()) return;
  const Projector projector(list);
  const Eigen::Matrix4f view = list.camera.view();
  std::vector<std::pair<float, const Mesh*>> sorted;
  for (const Mesh* m : translucent_) {
    const Eigen::Vector4f c = view * m->pose.translation().homogeneous();
    sorted.emplace_back(c.z(), m);  // more negative = farther
  }
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  gl_.UseProgram(program_);
  gl_.BindVertexArray(vao_);
  gl_.UniformMatrix4fv(mu.view_proj, 1, GL_FALSE, gl_view_proj.data());
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.DepthMask(GL_FALSE);
  gl_.Enable(GL_CULL_FACE);
  gl_.CullFace(GL_BACK);
  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  for (const auto& [z, m] : sorted) {
    gl_.Uniform4f(mu.color, m->color.r, m->color.g, m->color.b, m->color.a);
    gl_.Uniform1i(mu.mode, m->outline ? 1 : 0);
    if (m->shape == Shape::Triangles) drawTriangles(*m, 0.0f);
    for (const MeshDraw& part : meshParts(*m, 0.0f, projector)) {
      drawMeshPart(part);
    }
  }
  gl_.DepthMask(GL_TRUE);
}

// --- frame ---------------------------------------------------------------------------------

}  // namespace kinviz::render
