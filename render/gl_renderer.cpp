#include "render/gl_renderer.hpp"
#include "render/msaa_regions.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "render/font.hpp"
#include "render/gl_loader.hpp"
#include "render/gl_meshes.hpp"
#include "render/picture.hpp"
#include "render/screen_geometry.hpp"

namespace kinviz::render {
namespace {

constexpr int kMaxImageSize = 8192;

// ---------------------------------------------------------------------------------------------
// Shaders. Every fragment shader writes premultiplied alpha; blending is ONE, ONE_MINUS_SRC_ALPHA.
// ---------------------------------------------------------------------------------------------

constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModel;
uniform mat4 uViewProj;
uniform mat3 uNormalMatrix;
out vec3 vNormal;
out vec3 vWorld;
void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vWorld = world.xyz;
  vNormal = uNormalMatrix * aNormal;
  gl_Position = uViewProj * world;
}
)";

constexpr const char* kMeshFragment = R"(#version 330 core
in vec3 vNormal;
in vec3 vWorld;
uniform vec4 uColor;
uniform vec3 uLightDir;
uniform float uAmbient;
uniform vec3 uEye;
uniform vec3 uViewDir;
uniform int uOrtho;
uniform int uMode;  // 0 shaded, 1 shaded with edge darkening, 2 flat (outline hull)
out vec4 fragColor;
void main() {
  if (uMode == 2) {
    fragColor = vec4(uColor.rgb * uColor.a, uColor.a);
    return;
  }
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  float diffuse = max(dot(n, uLightDir), 0.0);
  float shade = uAmbient + (1.0 - uAmbient) * diffuse;
  if (uMode == 1) {
    vec3 v = uOrtho == 1 ? uViewDir : normalize(uEye - vWorld);
    shade *= mix(0.75, 1.0, smoothstep(0.0, 0.5, abs(dot(n, v))));
  }
  fragColor = vec4(uColor.rgb * shade * uColor.a, uColor.a);
}
)";

constexpr const char* kScreenVertex = R"(#version 330 core
layout(location = 0) in vec4 aPosition;  // pixel x, pixel y (down), NDC depth, kind
layout(location = 1) in vec4 aColor;
layout(location = 2) in vec4 aA;
layout(location = 3) in vec4 aB;
layout(location = 4) in vec4 aC;
uniform vec2 uViewport;
out vec4 vColor;
out vec4 vA;
flat out vec4 vB;
flat out vec4 vC;
void main() {
  // Pixel row 0 goes to GL row 0, so glReadPixels returns the rows top-down.
  gl_Position = vec4(aPosition.x / uViewport.x * 2.0 - 1.0, aPosition.y / uViewport.y * 2.0 - 1.0,
                     aPosition.z, 1.0);
  vColor = aColor;
  vA = aA;
  vB = aB;
  vC = aC;
}
)";

constexpr const char* kScreenFragment = R"(
in vec4 vColor;
in vec4 vA;
flat in vec4 vB;
flat in vec4 vC;
uniform sampler2D uAtlas;
out vec4 fragColor;

float sdSegment(vec2 p, vec2 a, vec2 b) {
  vec2 pa = p - a, ba = b - a;
  float h = clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
  return length(pa - ba * h);
}
float sdBox(vec2 p, vec2 b) {
  vec2 d = abs(p) - b;
  return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}
float sdTriangle(vec2 p, vec2 p0, vec2 p1, vec2 p2) {
  vec2 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;
  vec2 v0 = p - p0, v1 = p - p1, v2 = p - p2;
  vec2 pq0 = v0 - e0 * clamp(dot(v0, e0) / dot(e0, e0), 0.0, 1.0);
  vec2 pq1 = v1 - e1 * clamp(dot(v1, e1) / dot(e1, e1), 0.0, 1.0);
  vec2 pq2 = v2 - e2 * clamp(dot(v2, e2) / dot(e2, e2), 0.0, 1.0);
  float s = sign(e0.x * e2.y - e0.y * e2.x);
  vec2 d = min(min(vec2(dot(pq0, pq0), s * (v0.x * e0.y - v0.y * e0.x)),
                   vec2(dot(pq1, pq1), s * (v1.x * e1.y - v1.y * e1.x))),
               vec2(dot(pq2, pq2), s * (v2.x * e2.y - v2.y * e2.x)));
  return -sqrt(d.x) * sign(d.y);
}
// Fill (signed distance d, negative inside) with vColor over an outline of width o in vC.
vec4 filledWithOutline(float d, float o) {
  float fill = clamp(0.5 - d, 0.0, 1.0);
  float total = clamp(0.5 - (d - o), 0.0, 1.0);
  float ring = max(total - fill, 0.0);
  return vec4(vColor.rgb * vColor.a * fill + vC.rgb * vC.a * ring,
              vColor.a * fill + vC.a * ring);
}

void main() {
#if KIND == 0  // line: vA = (across, along), vB = (half width, dash length)
  {
    float cov = clamp(vB.x + 0.5 - abs(vA.x), 0.0, 1.0);
    if (vB.y > 0.0) {
      float m = mod(vA.y, 2.0 * vB.y);
      float inside = m <= vB.y ? min(m, vB.y - m) : max(vB.y - m, m - 2.0 * vB.y);
      cov *= clamp(inside + 0.5, 0.0, 1.0);
    }
    fragColor = vec4(vColor.rgb, 1.0) * (vColor.a * cov);
  }
#elif KIND == 1  // arrow: vA = (u, v, double head, outline), vB = (L, sw, hl, hw)
  {
    vec2 p = vA.xy;
    float L = vB.x, sw = vB.y, hl = vB.z, hw = vB.w;
    float tip = L;
    float d = sdTriangle(p, vec2(tip, 0.0), vec2(tip - hl, hw), vec2(tip - hl, -hw));
    if (vA.z > 0.5) {
      tip = L - 0.62 * hl;
      d = min(d, sdTriangle(p, vec2(tip, 0.0), vec2(tip - hl, hw), vec2(tip - hl, -hw)));
    }
    float shaft_end = max(tip - 0.6 * hl, 0.0);
    d = min(d, sdBox(p - vec2(0.5 * shaft_end, 0.0), vec2(0.5 * shaft_end, sw)));
    fragColor = filledWithOutline(d, vA.w);
  }
#elif KIND == 2  // marker: vA = (x, y), vB = (radius, shape, half line width, outline)
  {
    vec2 p = vA.xy;
    float R = vB.x, lw = vB.z;
    int shape = int(vB.y + 0.5);
    float d;
    if (shape == 0) {
      d = length(p) - R;
    } else if (shape == 1) {
      d = abs(length(p) - (R - lw)) - lw;
    } else if (shape == 2) {
      float a = 0.7071 * R;
      d = min(sdSegment(p, vec2(-a, -a), vec2(a, a)), sdSegment(p, vec2(-a, a), vec2(a, -a))) - lw;
    } else {
      float ring = abs(length(p) - (R - lw)) - lw;
      float c = 1.3 * R;
      float cross = min(sdSegment(p, vec2(-c, 0.0), vec2(c, 0.0)),
                        sdSegment(p, vec2(0.0, -c), vec2(0.0, c))) - lw;
      d = min(ring, cross);
    }
    fragColor = filledWithOutline(d, vB.w);
  }
#else  // glyph: vA = atlas uv, vB = (screen px per atlas px, halo px or 0, sdf per atlas px)
  {
    float s = texture(uAtlas, vA.xy).r * 255.0;
    float d = (s - 128.0) / vB.z * vB.x;  // screen pixels, positive inside
    float cov = clamp(d + 0.5 + vB.y, 0.0, 1.0);
    fragColor = vec4(vColor.rgb, 1.0) * (vColor.a * cov);
  }
#endif
}
)";

// ---------------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------------

// One fragment shader per kind (llvmpipe runs every branch of an uber-shader).
enum Kind { kLine = 0, kArrow = 1, kMarker = 2, kGlyph = 3 };
constexpr int kKinds = 4;

/// One vertex of the screen-space items (20 floats).
struct ScreenVertex {
  float position[4];  // px x, px y, NDC depth, kind
  float color[4];
  float a[4];
  float b[4];
  float c[4];
};

struct AtlasGlyph {
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // atlas texture coordinates
  float x_offset = 0, y_offset = 0;      // top-left corner relative to the pen, atlas pixels
  float width = 0, height = 0;           // atlas pixels
};

constexpr int kAtlasSize = 2048;
constexpr float kAtlasGlyphPx = 48.0f;  // SDF glyphs are rasterised at this size
constexpr int kAtlasPadding = 10;       // distance range outside the outline, atlas pixels

struct AtlasFull {};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string hex(unsigned v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04x", v);
  return buf;
}

void setColor(float dst[4], const Color& c) {
  dst[0] = c.r, dst[1] = c.g, dst[2] = c.b, dst[3] = c.a;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Implementation
// ---------------------------------------------------------------------------------------------

struct GlRenderer::Impl {
  GlContext context;
  const GlFunctions& gl;
  int samples = 4;
  bool whole_frame_msaa = false;  // RendererOptions::multisample_whole_frame
  int max_size = kMaxImageSize;
  std::vector<std::string> warnings;
  RenderTimings timings;

  GLuint mesh_program = 0;
  std::array<GLuint, kKinds> screen_programs{};
  struct {
    GLint model, view_proj, normal_matrix, color, light_dir, ambient, eye, view_dir, ortho, mode;
  } mu{};
  std::array<GLint, kKinds> su_viewport{}, su_atlas{};
  struct Batch {
    Kind kind;
    std::size_t first, count;
  };
  std::vector<Batch> batches;  // consecutive vertex ranges of one kind, in drawing order

  GLuint mesh_vao = 0, mesh_vbo = 0, mesh_ibo = 0;
  struct Range {
    GLsizei count = 0;
    std::size_t offset = 0;  // bytes into the index buffer
  };
  static constexpr std::size_t kDetails = kRoundSegments.size();
  Range box_range;
  // Cylinder, sphere, cone (Shape order without box and capsule), one range per detail level.
  std::array<std::array<Range, kDetails>, 3> round_ranges{};

  GLuint screen_vao = 0, screen_vbo = 0;
  std::size_t screen_capacity = 0;  // vertices
  std::vector<ScreenVertex> verts;

  int fb_width = 0, fb_height = 0;
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_color = 0, resolve_depth = 0;

  const FontSet* fonts = nullptr;
  GLuint atlas_texture = 0;
  std::vector<std::uint8_t> atlas_pixels;
  std::map<std::pair<int, int>, AtlasGlyph> atlas_glyphs;  // (style, glyph index)
  int atlas_x = 0, atlas_y = 0, atlas_row = 0;

  // Per frame.
  int width = 0, height = 0;
  float scale = 1;

  explicit Impl(const RendererOptions& options)
      : context(options.backend),
        gl(context.gl()),
        samples(options.samples),
        whole_frame_msaa(options.multisample_whole_frame) {
    if (options.samples < 1) {
      throw std::invalid_argument("renderer: samples must be at least 1, got " +
                                  std::to_string(options.samples));
    }
    GLint max_samples = 1, max_rb = 0, max_viewport[2] = {0, 0};
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
    gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
    max_size = std::min({kMaxImageSize, int(max_rb), int(max_viewport[0]), int(max_viewport[1])});
    if (samples > max_samples) {
      warnings.push_back("samples clamped from " + std::to_string(samples) + " to " +
                         std::to_string(max_samples) + " (GL_MAX_SAMPLES of " +
                         context.description() + ")");
      samples = std::max(1, int(max_samples));
    }
    createPrograms();
    createMeshes();
    createScreenBuffers();
    createAtlas();
    checkGl("initialisation");
  }

  ~Impl() {
    try {
      context.makeCurrent();
    } catch (const GlError&) {
      return;  // the context is gone; its objects went with it
    }
    gl.DeleteProgram(mesh_program);
    for (const GLuint p : screen_programs) gl.DeleteProgram(p);
    gl.DeleteVertexArrays(1, &mesh_vao);
    gl.DeleteVertexArrays(1, &screen_vao);
    const GLuint buffers[] = {mesh_vbo, mesh_ibo, screen_vbo};
    gl.DeleteBuffers(3, buffers);
    gl.DeleteTextures(1, &atlas_texture);
    deleteFramebuffers();
  }

  void checkGl(const char* where) const {
    const GLenum err = gl.GetError();
    if (err != GL_NO_ERROR) {
      throw GlError(std::string("renderer: GL error ") + hex(err) + " during " + where + " (" +
                    glBackendName(context.backend()) + ": " + context.description() +
                    "; try the other --gl backend)");
    }
  }

  // --- set-up --------------------------------------------------------------------------------

  GLuint compile(GLenum type, const char* source, const char* name) {
    const GLuint shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {0};
      gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
      gl.DeleteShader(shader);
      throw GlError(std::string("renderer: shader ") + name + " does not compile: " + log);
    }
    return shader;
  }

  GLuint link(const char* vs, const char* fs, const char* name) {
    const GLuint v = compile(GL_VERTEX_SHADER, vs, name);
    const GLuint f = compile(GL_FRAGMENT_SHADER, fs, name);
    const GLuint program = gl.CreateProgram();
    gl.AttachShader(program, v);
    gl.AttachShader(program, f);
    gl.LinkProgram(program);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    GLint ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {0};
      gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
      gl.DeleteProgram(program);
      throw GlError(std::string("renderer: program ") + name + " does not link: " + log);
    }
    return program;
  }

  void createPrograms() {
    mesh_program = link(kMeshVertex, kMeshFragment, "mesh");
    const auto m = [&](const char* n) { return gl.GetUniformLocation(mesh_program, n); };
    mu = {m("uModel"),   m("uViewProj"), m("uNormalMatrix"), m("uColor"), m("uLightDir"),
          m("uAmbient"), m("uEye"),      m("uViewDir"),      m("uOrtho"), m("uMode")};
    const char* names[kKinds] = {"line", "arrow", "marker", "glyph"};
    for (int k = 0; k < kKinds; ++k) {
      const std::string fragment =
          "#version 330 core\n#define KIND " + std::to_string(k) + "\n" + kScreenFragment;
      screen_programs[k] = link(kScreenVertex, fragment.c_str(), names[k]);
      su_viewport[k] = gl.GetUniformLocation(screen_programs[k], "uViewport");
      su_atlas[k] = gl.GetUniformLocation(screen_programs[k], "uAtlas");
    }
  }

  void createMeshes() {
    std::vector<MeshVertex> vertices;
    std::vector<std::uint32_t> indices;
    const auto add = [&](const UnitMesh& mesh, Range& range) {
      const auto base = static_cast<std::uint32_t>(vertices.size());
      range = {GLsizei(mesh.indices.size()), indices.size() * sizeof(std::uint32_t)};
      vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
      for (const std::uint32_t k : mesh.indices) indices.push_back(base + k);
    };
    add(unitBox(), box_range);
    for (std::size_t d = 0; d < kDetails; ++d) {
      const int n = kRoundSegments[d];
      add(unitCylinder(n), round_ranges[0][d]);
      add(unitSphere(n / 2, n), round_ranges[1][d]);
      add(unitCone(n), round_ranges[2][d]);
    }
    gl.GenVertexArrays(1, &mesh_vao);
    gl.BindVertexArray(mesh_vao);
    gl.GenBuffers(1, &mesh_vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh_vbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(MeshVertex)),
                  vertices.data(), GL_STATIC_DRAW);
    gl.GenBuffers(1, &mesh_ibo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_ibo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)),
                  indices.data(), GL_STATIC_DRAW);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), nullptr);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                           reinterpret_cast<const void*>(offsetof(MeshVertex, normal)));
    gl.EnableVertexAttribArray(1);
    gl.BindVertexArray(0);
  }

  void createScreenBuffers() {
    gl.GenVertexArrays(1, &screen_vao);
    gl.BindVertexArray(screen_vao);
    gl.GenBuffers(1, &screen_vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, screen_vbo);
    screen_capacity = 4096;
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(screen_capacity * sizeof(ScreenVertex)), nullptr,
                  GL_DYNAMIC_DRAW);
    for (int i = 0; i < 5; ++i) {
      gl.VertexAttribPointer(i, 4, GL_FLOAT, GL_FALSE, sizeof(ScreenVertex),
                             reinterpret_cast<const void*>(std::size_t(i) * 4 * sizeof(float)));
      gl.EnableVertexAttribArray(i);
    }
    gl.BindVertexArray(0);
  }

  void createAtlas() {
    atlas_pixels.assign(std::size_t(kAtlasSize) * kAtlasSize, 0);
    gl.GenTextures(1, &atlas_texture);
    gl.BindTexture(GL_TEXTURE_2D, atlas_texture);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, kAtlasSize, kAtlasSize, 0, GL_RED, GL_UNSIGNED_BYTE,
                  atlas_pixels.data());
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }

  void resetAtlas() {
    atlas_used_rows = kAtlasSize;
    beginAtlasFrame();
  }

  void deleteFramebuffers() {
    const GLuint fbos[] = {msaa_fbo, resolve_fbo};
    gl.DeleteFramebuffers(2, fbos);
    const GLuint rbs[] = {msaa_color, msaa_depth, resolve_color, resolve_depth};
    gl.DeleteRenderbuffers(4, rbs);
    msaa_fbo = msaa_color = msaa_depth = resolve_fbo = resolve_color = resolve_depth = 0;
    fb_width = fb_height = 0;
  }

  void checkFramebuffer(const char* which) {
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      const std::string size = std::to_string(width) + " x " + std::to_string(height);
      deleteFramebuffers();
      throw GlError(std::string("renderer: ") + which + " framebuffer incomplete: status " +
                    hex(status) + " at " + size + " with " + std::to_string(samples) +
                    " samples (try a smaller size, fewer --samples or the other --gl backend)");
    }
  }

  void ensureFramebuffers() {
    if (fb_width == width && fb_height == height) return;
    deleteFramebuffers();
    const auto renderbuffer = [&](GLuint& rb, GLenum format, int n) {
      gl.GenRenderbuffers(1, &rb);
      gl.BindRenderbuffer(GL_RENDERBUFFER, rb);
      if (n > 1) {
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, format, width, height);
      } else {
        gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
      }
    };
    gl.GenFramebuffers(1, &resolve_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    renderbuffer(resolve_color, GL_RGBA8, 1);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                               resolve_color);
    if (samples == 1) {  // drawn directly, so it needs its own depth buffer
      renderbuffer(resolve_depth, GL_DEPTH24_STENCIL8, 1);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                 resolve_depth);
    }
    const GLenum oom = gl.GetError();
    if (oom != GL_NO_ERROR) {
      deleteFramebuffers();
      throw GlError("renderer: cannot allocate a " + std::to_string(width) + " x " +
                    std::to_string(height) + " framebuffer (GL error " + hex(oom) +
                    "; out of memory? try a smaller size or fewer --samples)");
    }
    checkFramebuffer("resolve");
    if (samples > 1) {
      gl.GenFramebuffers(1, &msaa_fbo);
      gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
      renderbuffer(msaa_color, GL_RGBA8, samples);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color);
      renderbuffer(msaa_depth, GL_DEPTH24_STENCIL8, samples);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                 msaa_depth);
      const GLenum err = gl.GetError();
      if (err != GL_NO_ERROR) {
        deleteFramebuffers();
        throw GlError("renderer: cannot allocate a " + std::to_string(width) + " x " +
                      std::to_string(height) + " framebuffer with " + std::to_string(samples) +
                      " samples (GL error " + hex(err) +
                      "; out of memory? try a smaller size or fewer --samples)");
      }
      checkFramebuffer("multisample");
    }
    fb_width = width;
    fb_height = height;
  }

  ScreenVertex vertex(const Eigen::Vector2f& px, float depth, Kind kind, const Color& color) const {
    ScreenVertex v{};
    v.position[0] = px.x(), v.position[1] = px.y(), v.position[2] = depth;
    v.position[3] = float(kind);
    setColor(v.color, color);
    return v;
  }

  // Two triangles from four corners (in order around the quad).
  void quad(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c,
            const ScreenVertex& d) {
    verts.insert(verts.end(), {a, b, c, a, c, d});
  }

  // --- polylines -----------------------------------------------------------------------------

  void addPolyline(const ScreenPolyline& line) {
    const float hw = line.half_width;
    if (!(hw > 0.0f)) return;
    const float total = line.length;
    const float dash = line.dash_px;
    const float hwf = hw + 1.0f;  // geometry reaches one pixel beyond the edge for the ramp
    for (const ScreenPolyline::Run& run : line.runs) {
      if (run.px.size() < 2) continue;
      const std::size_t n = run.px.size();
      std::vector<Eigen::Vector2f> normals(n - 1);
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const Eigen::Vector2f d = (run.px[i + 1] - run.px[i]).normalized();
        normals[i] = {-d.y(), d.x()};
      }
      std::vector<ScreenVertex> left(n), right(n);
      for (std::size_t i = 0; i < n; ++i) {
        Eigen::Vector2f offset;
        float across = hwf;
        if (i == 0 || i == n - 1) {
          offset = normals[i == 0 ? 0 : n - 2] * hwf;
        } else {
          const Eigen::Vector2f sum = normals[i - 1] + normals[i];
          if (sum.norm() < 1e-3f) {
            offset = normals[i] * hwf;
          } else {
            const Eigen::Vector2f m = sum.normalized();
            float len = hwf / std::max(m.dot(normals[i]), 1e-3f);
            const float limit = 2.5f * hwf;  // miter limit: beyond it the corner is cut
            if (len > limit) {
              across = hwf * limit / len;
              len = limit;
            }
            offset = m * len;
          }
        }
        const float along = run.along[i];
        Color c = line.color;
        if (line.fade) c.a *= total > 0 ? along / total : 1.0f;
        for (int side = 0; side < 2; ++side) {
          const float sgn = side == 0 ? 1.0f : -1.0f;
          ScreenVertex v = vertex(run.px[i] + sgn * offset, run.depth[i], kLine, c);
          v.a[0] = sgn * across;
          v.a[1] = along;
          v.b[0] = hw;
          v.b[1] = dash;
          (side == 0 ? left : right)[i] = v;
        }
      }
      for (std::size_t i = 0; i + 1 < n; ++i) quad(left[i], left[i + 1], right[i + 1], right[i]);
    }
  }

  // --- arrows --------------------------------------------------------------------------------

  void addArrow(const ScreenArrow& arrow) {
    if (!arrow.visible) return;
    const float L = arrow.length, sw = arrow.shaft_half_width, hl = arrow.head_length,
                hw = arrow.head_half_width, outline = arrow.outline_px;
    const Eigen::Vector2f e = arrow.dir, nrm{-e.y(), e.x()};
    const float pad = outline + 1.5f;
    const float ext = std::max(hw, sw) + pad;
    ScreenVertex base = vertex({0, 0}, 0, kArrow, arrow.fill);
    base.a[2] = arrow.heads > 1 ? 1.0f : 0.0f;
    base.a[3] = outline;
    base.b[0] = L, base.b[1] = sw, base.b[2] = hl, base.b[3] = hw;
    setColor(base.c, arrow.outline_color);
    const auto corner = [&](float u, float v) {
      ScreenVertex c = base;
      const Eigen::Vector2f p = arrow.tail + u * e + v * nrm;
      c.position[0] = p.x(), c.position[1] = p.y();
      c.a[0] = u, c.a[1] = v;
      return c;
    };
    quad(corner(-pad, -ext), corner(L + pad, -ext), corner(L + pad, ext), corner(-pad, ext));
  }

  // --- markers -------------------------------------------------------------------------------

  void addMarker(const ScreenMarker& marker) {
    if (!marker.visible) return;
    const float R = marker.radius, lw = marker.line_half_width, outline = marker.outline_px;
    const float ext = 1.3f * R + lw + outline + 1.5f;
    const Eigen::Vector2f& centre = marker.centre;
    ScreenVertex base = vertex(centre, 0, kMarker, marker.fill);
    base.b[0] = R;
    base.b[1] = float(static_cast<int>(marker.shape));
    base.b[2] = lw;
    base.b[3] = outline;
    setColor(base.c, marker.outline_color);
    const auto corner = [&](float x, float y) {
      ScreenVertex c = base;
      c.position[0] = centre.x() + x, c.position[1] = centre.y() + y;
      c.a[0] = x, c.a[1] = y;
      return c;
    };
    quad(corner(-ext, -ext), corner(ext, -ext), corner(ext, ext), corner(-ext, ext));
  }

  // --- text ----------------------------------------------------------------------------------

  // The atlas is laid out afresh for every draw list, in the order its texts use the glyphs, so
  // the picture depends on the draw list alone and not on what the renderer drew before (frame
  // ranges and fresh renderers give the same bytes as one long run). Distance fields are cached
  // on the CPU, so a frame only copies them into place and uploads the rows it uses.
  std::map<std::pair<int, int>, GlyphSdf> sdf_cache;
  int atlas_used_rows = 0;  ///< rows of atlas_pixels that the previous frame wrote
  bool atlas_dirty = false;

  void beginAtlasFrame() {
    atlas_glyphs.clear();
    std::fill_n(atlas_pixels.begin(), std::size_t(atlas_used_rows) * kAtlasSize, 0);
    atlas_x = atlas_y = atlas_row = 0;
    atlas_dirty = atlas_used_rows > 0;
  }

  void uploadAtlas() {
    const int rows = std::max(atlas_used_rows, std::min(kAtlasSize, atlas_y + atlas_row + 1));
    if (!atlas_dirty && rows == atlas_used_rows) return;
    gl.BindTexture(GL_TEXTURE_2D, atlas_texture);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (rows > 0)
      gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kAtlasSize, rows, GL_RED, GL_UNSIGNED_BYTE,
                       atlas_pixels.data());
    atlas_used_rows = std::min(kAtlasSize, atlas_y + atlas_row + 1);
    atlas_dirty = false;
  }

  const AtlasGlyph& atlasGlyph(FontStyle style, int glyph) {
    const auto key = std::make_pair(static_cast<int>(style), glyph);
    const auto it = atlas_glyphs.find(key);
    if (it != atlas_glyphs.end()) return it->second;
    auto cached = sdf_cache.find(key);
    if (cached == sdf_cache.end())
      cached =
          sdf_cache.emplace(key, fonts->face(style).sdf(glyph, kAtlasGlyphPx, kAtlasPadding)).first;
    const GlyphSdf& sdf = cached->second;
    AtlasGlyph g;
    if (sdf.width > 0 && sdf.height > 0) {
      if (atlas_x + sdf.width + 1 > kAtlasSize) {
        atlas_x = 0;
        atlas_y += atlas_row + 1;
        atlas_row = 0;
      }
      if (atlas_y + sdf.height + 1 > kAtlasSize) throw AtlasFull{};
      for (int y = 0; y < sdf.height; ++y) {
        std::copy_n(sdf.values.data() + std::size_t(y) * sdf.width, sdf.width,
                    atlas_pixels.data() + std::size_t(atlas_y + y) * kAtlasSize + atlas_x);
      }
      atlas_dirty = true;
      const float inv = 1.0f / float(kAtlasSize);
      g = {float(atlas_x) * inv,
           float(atlas_y) * inv,
           float(atlas_x + sdf.width) * inv,
           float(atlas_y + sdf.height) * inv,
           float(sdf.x_offset),
           float(sdf.y_offset),
           float(sdf.width),
           float(sdf.height)};
      atlas_x += sdf.width + 1;
      atlas_row = std::max(atlas_row, sdf.height);
    }
    return atlas_glyphs.emplace(key, g).first->second;
  }

  // A finished label: its halo pass, then its glyphs, at the pen positions the finishing pass
  // gave them.
  void addLabel(const FinishedLabel& label) {
    const float halo = label.halo_px;
    for (int pass = halo > 0.0f ? 0 : 1; pass < 2; ++pass) {
      const Color& color = pass == 0 ? label.halo_color : label.color;
      for (const FinishedGlyph& pg : label.glyphs) {
        const AtlasGlyph& ag = atlasGlyph(pg.style, pg.glyph);
        if (ag.width <= 0) continue;
        const float k = pg.size_px / kAtlasGlyphPx;
        const float x0 = pg.x + ag.x_offset * k;
        const float y0 = pg.y + ag.y_offset * k;
        const float x1 = x0 + ag.width * k, y1 = y0 + ag.height * k;
        ScreenVertex base = vertex({0, 0}, 0, kGlyph, color);
        base.b[0] = k;
        base.b[1] = pass == 0 ? halo : 0.0f;
        base.b[2] = 128.0f / float(kAtlasPadding);
        const auto corner = [&](float x, float y, float u, float v) {
          ScreenVertex c = base;
          c.position[0] = x, c.position[1] = y;
          c.a[0] = u, c.a[1] = v;
          return c;
        };
        quad(corner(x0, y0, ag.u0, ag.v0), corner(x1, y0, ag.u1, ag.v0),
             corner(x1, y1, ag.u1, ag.v1), corner(x0, y1, ag.u0, ag.v1));
      }
    }
  }

  // --- meshes --------------------------------------------------------------------------------

  struct MeshDraw {
    const Range* range;  // the unit mesh
    Eigen::Matrix4f model;
  };

  // The unit-mesh draws that make up one solid (screen_geometry.hpp), grown by `grow` world
  // units (outline hull), with round parts at the solid's level of detail.
  std::vector<MeshDraw> meshParts(const Mesh& mesh, float grow, const Projector& p) const {
    const std::size_t detail = std::size_t(solidDetail(mesh, p));
    std::vector<MeshDraw> out;
    for (const SolidPart& part : solidParts(mesh, grow)) {
      const Range* range =
          part.unit == SolidPart::Box ? &box_range : &round_ranges[part.unit - 1][detail];
      out.push_back({range, part.model});
    }
    return out;
  }

  void drawMeshPart(const MeshDraw& part) {
    const Eigen::Matrix3f normal = part.model.topLeftCorner<3, 3>().inverse().transpose();
    gl.UniformMatrix4fv(mu.model, 1, GL_FALSE, part.model.data());
    gl.UniformMatrix3fv(mu.normal_matrix, 1, GL_FALSE, normal.data());
    gl.DrawElements(GL_TRIANGLES, part.range->count, GL_UNSIGNED_INT,
                    reinterpret_cast<const void*>(part.range->offset));
  }

  void drawMeshes(const DrawList& list, const Eigen::Matrix4f& gl_view_proj) {
    const Projector projector(list);
    std::vector<const Mesh*> opaque, translucent;
    for (const Mesh& m : list.meshes) {
      if (!isDrawable(m)) continue;
      (m.color.a >= 1.0f ? opaque : translucent).push_back(&m);
    }
    if (opaque.empty() && translucent.empty()) return;
    const Camera& cam = list.camera;
    gl.UseProgram(mesh_program);
    gl.BindVertexArray(mesh_vao);
    gl.UniformMatrix4fv(mu.view_proj, 1, GL_FALSE, gl_view_proj.data());
    const Eigen::Vector3f light = list.light.direction.normalized();
    gl.Uniform3f(mu.light_dir, light.x(), light.y(), light.z());
    gl.Uniform1f(mu.ambient, std::clamp(list.light.ambient, 0.0f, 1.0f));
    gl.Uniform3f(mu.eye, cam.eye.x(), cam.eye.y(), cam.eye.z());
    const Eigen::Vector3f view_dir = (cam.eye - cam.target).normalized();
    gl.Uniform3f(mu.view_dir, view_dir.x(), view_dir.y(), view_dir.z());
    gl.Uniform1i(mu.ortho, cam.projection == Projection::Orthographic ? 1 : 0);

    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Enable(GL_CULL_FACE);
    // The y flip (rows top-down) mirrors the picture, so outward faces wind clockwise.
    gl.FrontFace(GL_CW);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    for (const Mesh* m : opaque) {
      gl.Uniform4f(mu.color, m->color.r, m->color.g, m->color.b, 1.0f);
      gl.Uniform1i(mu.mode, m->outline ? 1 : 0);
      gl.CullFace(GL_BACK);
      for (const MeshDraw& part : meshParts(*m, 0.0f, projector)) drawMeshPart(part);
    }
    // Outline hulls: the back faces of each solid grown by the outline width, drawn behind it.
    gl.CullFace(GL_FRONT);
    gl.Uniform1i(mu.mode, 2);
    for (const Mesh* m : opaque) {
      if (!m->outline) continue;
      const Eigen::Vector3f centre = m->pose.translation();
      const float grow = 1.25f * scale * cam.worldPerPixel(centre, height);
      const Color dark = darker(m->color, 0.3f);
      gl.Uniform4f(mu.color, dark.r, dark.g, dark.b, 1.0f);
      for (const MeshDraw& part : meshParts(*m, grow, projector)) drawMeshPart(part);
    }
    gl.CullFace(GL_BACK);
    translucent_meshes = std::move(translucent);
  }

  std::vector<const Mesh*> translucent_meshes;

  void drawTranslucentMeshes(const DrawList& list, const Eigen::Matrix4f& gl_view_proj) {
    if (translucent_meshes.empty()) return;
    const Projector projector(list);
    const Eigen::Matrix4f view = list.camera.view();
    std::vector<std::pair<float, const Mesh*>> sorted;
    for (const Mesh* m : translucent_meshes) {
      const Eigen::Vector4f c = view * m->pose.translation().homogeneous();
      sorted.emplace_back(c.z(), m);  // more negative = farther
    }
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    gl.UseProgram(mesh_program);
    gl.BindVertexArray(mesh_vao);
    gl.UniformMatrix4fv(mu.view_proj, 1, GL_FALSE, gl_view_proj.data());
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    for (const auto& [z, m] : sorted) {
      gl.Uniform4f(mu.color, m->color.r, m->color.g, m->color.b, m->color.a);
      gl.Uniform1i(mu.mode, m->outline ? 1 : 0);
      for (const MeshDraw& part : meshParts(*m, 0.0f, projector)) {
        drawMeshPart(part);
      }
    }
    gl.DepthMask(GL_TRUE);
  }

  // --- frame ---------------------------------------------------------------------------------

  // Records that the vertices added since the last batch are of `kind`.
  void closeBatch(Kind kind) {
    const std::size_t first = batches.empty() ? 0 : batches.back().first + batches.back().count;
    if (verts.size() > first) batches.push_back({kind, first, verts.size() - first});
  }

  // Draws the batches whose vertices lie in [begin, end).
  void drawBatches(std::size_t begin, std::size_t end) {
    for (const Batch& b : batches) {
      if (b.first < begin || b.first >= end) continue;
      gl.UseProgram(screen_programs[b.kind]);
      gl.Uniform2f(su_viewport[b.kind], float(width), float(height));
      if (b.kind == kGlyph) gl.Uniform1i(su_atlas[b.kind], 0);
      gl.DrawArrays(GL_TRIANGLES, GLint(b.first), GLsizei(b.count));
    }
  }

  void uploadScreenVertices() {
    gl.BindBuffer(GL_ARRAY_BUFFER, screen_vbo);
    if (verts.size() > screen_capacity) {
      while (screen_capacity < verts.size()) screen_capacity *= 2;
      gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(screen_capacity * sizeof(ScreenVertex)), nullptr,
                    GL_DYNAMIC_DRAW);
    }
    if (!verts.empty()) {
      gl.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(verts.size() * sizeof(ScreenVertex)),
                       verts.data());
    }
  }

  void render(const DrawList& unfinished_or_finished, Image& out,
              const GlOverlay* overlay = nullptr) {
    const auto t0 = std::chrono::steady_clock::now();
    // A list that has not been through the finishing pass is finished here, as a still.
    std::optional<DrawList> finished_copy;
    if (!unfinished_or_finished.finished.done) {
      finished_copy = unfinished_or_finished;
      finishPicture(*finished_copy);
    }
    const DrawList& list = finished_copy ? *finished_copy : unfinished_or_finished;
    const FinishedPicture& fin = list.finished;
    if (list.width < 1 || list.height < 1 || list.width > max_size || list.height > max_size) {
      throw std::invalid_argument("renderer: image size " + std::to_string(list.width) + " x " +
                                  std::to_string(list.height) + " is out of range (expected 1.." +
                                  std::to_string(max_size) + " in each direction)");
    }
    if (!(list.scale > 0.0f) || !std::isfinite(list.scale)) {
      throw std::invalid_argument("renderer: draw list scale must be a positive number, got " +
                                  std::to_string(list.scale));
    }
    width = list.width;
    height = list.height;
    scale = list.scale;
    context.makeCurrent();
    ensureFramebuffers();
    if (!fonts && !fin.labels.empty()) fonts = &defaultFonts();

    const float aspect = float(width) / float(height);
    const Eigen::Matrix4f view_proj = list.camera.projectionMatrix(aspect) * list.camera.view();
    Eigen::Matrix4f flip = Eigen::Matrix4f::Identity();
    flip(1, 1) = -1.0f;
    const Eigen::Matrix4f gl_view_proj = flip * view_proj;

    // Screen-space geometry: depth-tested polylines first, then everything drawn on top.
    verts.clear();
    batches.clear();
    for (const ScreenPolyline& p : fin.polylines) {
      if (!p.on_top) addPolyline(p);
    }
    closeBatch(kLine);
    const std::size_t depth_tested = verts.size();
    for (const ScreenPolyline& p : fin.polylines) {
      if (p.on_top) addPolyline(p);
    }
    closeBatch(kLine);
    for (const ScreenArrow& a : fin.arrows) addArrow(a);
    closeBatch(kArrow);
    for (const ScreenMarker& m : fin.markers) addMarker(m);
    closeBatch(kMarker);
    for (const LeaderLine& l : fin.leaders) {
      ScreenPolyline line;
      line.half_width = l.half_width;
      line.color = l.color;
      line.length = (l.to - l.from).norm();
      line.runs.push_back({{l.from, l.to}, {0.0f, 0.0f}, {0.0f, line.length}});
      addPolyline(line);
    }
    closeBatch(kLine);
    const std::size_t before_text = verts.size();
    const auto addTexts = [&] {
      for (const FinishedLabel& label : fin.labels) addLabel(label);
    };
    beginAtlasFrame();
    try {
      addTexts();
    } catch (const AtlasFull&) {
      resetAtlas();
      verts.resize(before_text);
      try {
        addTexts();
      } catch (const AtlasFull&) {
        throw std::invalid_argument(
            "renderer: the texts of this draw list need more distinct glyphs than the glyph "
            "atlas holds");
      }
    }
    closeBatch(kGlyph);
    uploadAtlas();

    const Color& bg = list.background;
    const auto clearColor = [&] {
      if (list.transparent) {
        gl.ClearColor(0, 0, 0, 0);
      } else {
        gl.ClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
      }
    };
    const auto screenState = [&] {
      gl.BindVertexArray(screen_vao);
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, atlas_texture);
      gl.Disable(GL_CULL_FACE);
      gl.Enable(GL_BLEND);
      gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    };
    // The solids with the depth-tested lines under and between them, then the translucent
    // solids, into the bound framebuffer (cleared by the caller).
    const auto drawSolids = [&] {
      drawMeshes(list, gl_view_proj);
      screenState();
      gl.Enable(GL_DEPTH_TEST);
      gl.DepthFunc(GL_LEQUAL);
      gl.DepthMask(GL_FALSE);
      drawBatches(0, depth_tested);
      drawTranslucentMeshes(list, gl_view_proj);
    };
    const auto clearColorAndDepth = [&] {
      clearColor();
      gl.ClearDepth(1.0);
      gl.DepthMask(GL_TRUE);
      gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    };
    uploadScreenVertices();
    gl.Viewport(0, 0, width, height);
    if (samples == 1) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
      clearColorAndDepth();
      drawSolids();
    } else {
      // The whole frame single-sampled first (background and depth-tested lines), then the
      // multisampled pass only over the solids' regions (msaa_regions.hpp): clear each region,
      // draw the solids and the depth-tested lines once, scissored to the regions' bounding
      // box, and resolve each region over the single-sampled picture. The multisampled buffer
      // outside the regions is never cleared or resolved, so what is drawn there is discarded.
      gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
      clearColor();
      gl.Clear(GL_COLOR_BUFFER_BIT);
      screenState();
      gl.Disable(GL_DEPTH_TEST);
      drawBatches(0, depth_tested);
      const std::vector<PixelRect> regions =
          whole_frame_msaa ? std::vector<PixelRect>{{0, 0, width, height}}
                           : solidRegions(list, width, height, 3.0f * scale + 3.0f);
      if (!regions.empty()) {
        int x0 = width, y0 = height, x1 = 0, y1 = 0;
        for (const PixelRect& r : regions) {
          x0 = std::min(x0, r.x), y0 = std::min(y0, r.y);
          x1 = std::max(x1, r.x + r.w), y1 = std::max(y1, r.y + r.h);
        }
        gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
        gl.Enable(GL_SCISSOR_TEST);
        for (const PixelRect& r : regions) {
          gl.Scissor(r.x, r.y, r.w, r.h);
          clearColorAndDepth();
        }
        gl.Scissor(x0, y0, x1 - x0, y1 - y0);
        drawSolids();
        gl.Disable(GL_SCISSOR_TEST);
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
        for (const PixelRect& r : regions) {
          gl.BlitFramebuffer(r.x, r.y, r.x + r.w, r.y + r.h, r.x, r.y, r.x + r.w, r.y + r.h,
                             GL_COLOR_BUFFER_BIT, GL_NEAREST);
        }
      }
      gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    }

    // Everything drawn on top (on_top lines, arrows over the solids, markers, labels).
    screenState();
    gl.Disable(GL_DEPTH_TEST);
    drawBatches(depth_tested, verts.size());
    gl.DepthMask(GL_TRUE);
    translucent_meshes.clear();

    if (overlay && *overlay) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
      gl.Viewport(0, 0, width, height);
      gl.Disable(GL_DEPTH_TEST);
      gl.Disable(GL_CULL_FACE);
      gl.Enable(GL_BLEND);
      gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      (*overlay)(gl, width, height);
      checkGl("overlay");
    }
    gl.Finish();
    checkGl("drawing");
    timings.draw_ms = msSince(t0);

    const auto t1 = std::chrono::steady_clock::now();
    if (out.width != width || out.height != height) out = Image(width, height);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    checkGl("read-back");
    if (list.transparent || bg.a < 1.0f) unpremultiply(out);
    timings.readback_ms = msSince(t1);
  }

  // Premultiplied (as blended) -> straight alpha (as PNG wants).
  static void unpremultiply(Image& img) {
    std::uint8_t* p = img.rgba.data();
    const std::size_t n = img.rgba.size() / 4;
    for (std::size_t i = 0; i < n; ++i, p += 4) {
      const unsigned a = p[3];
      if (a == 255) continue;
      if (a == 0) {
        p[0] = p[1] = p[2] = 0;
        continue;
      }
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::min(255u, (p[k] * 255u + a / 2) / a));
    }
  }
};

// ---------------------------------------------------------------------------------------------

GlRenderer::GlRenderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
GlRenderer::~GlRenderer() = default;

void GlRenderer::render(const DrawList& list, Image& out) {
  impl_->render(list, out);
}
void GlRenderer::render(const DrawList& list, Image& out, const GlOverlay& overlay) {
  impl_->render(list, out, &overlay);
}
RenderTimings GlRenderer::lastTimings() const {
  return impl_->timings;
}
int GlRenderer::samples() const {
  return impl_->samples;
}
int GlRenderer::maxImageSize() const {
  return impl_->max_size;
}
const std::vector<std::string>& GlRenderer::warnings() const {
  return impl_->warnings;
}
std::string GlRenderer::description() const {
  return std::string(glBackendName(impl_->context.backend())) + ": " + impl_->context.description();
}

}  // namespace kinviz::render
