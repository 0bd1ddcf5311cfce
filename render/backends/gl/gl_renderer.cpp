#include "render/backends/gl/gl_renderer.hpp"
#include "render/finish/msaa_regions.hpp"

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

#include "render/backends/gl/gl_glyph_atlas.hpp"
#include "render/backends/gl/gl_loader.hpp"
#include "render/backends/gl/gl_screen_vertices.hpp"
#include "render/backends/gl/gl_shader_sources.hpp"
#include "render/backends/gl/gl_solid_pass.hpp"
#include "render/finish/picture.hpp"
#include "render/finish/screen_geometry.hpp"
#include "render/solids/unit_meshes.hpp"
#include "render/text/font.hpp"

namespace kinviz::render {
namespace {

constexpr int kMaxImageSize = 8192;

// Shaders: render/backends/gl/shaders/*.glsl, embedded at build time (gl_shader_sources.hpp). Every
// fragment shader writes premultiplied alpha; blending is ONE, ONE_MINUS_SRC_ALPHA.

// ---------------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------------

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string hex(unsigned v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04x", v);
  return buf;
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

  std::array<GLuint, kScreenKinds> screen_programs{};
  std::array<GLint, kScreenKinds> su_viewport{}, su_atlas{};

  std::unique_ptr<GlSolidPass> solids;  // the shaded solids (gl_solid_pass.hpp)

  GLuint screen_vao = 0, screen_vbo = 0;
  std::size_t screen_capacity = 0;  // vertices
  ScreenVertices screen;            // this frame's screen-space vertices (gl_screen_vertices.hpp)

  int fb_width = 0, fb_height = 0;
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_color = 0, resolve_depth = 0;

  const FontSet* fonts = nullptr;

  std::unique_ptr<GlGlyphAtlas> atlas;

  // Per frame: the framebuffer's size; per draw list: its size and scale.
  int frame_width = 0, frame_height = 0;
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
    createScreenBuffers();
    atlas = std::make_unique<GlGlyphAtlas>(gl);
    checkGl("initialisation");
  }

  ~Impl() {
    try {
      context.makeCurrent();
    } catch (const GlError&) {
      if (atlas) atlas->abandon();
      if (solids) solids->abandon();
      return;  // the context is gone; its objects went with it
    }
    solids.reset();
    for (const GLuint p : screen_programs) gl.DeleteProgram(p);
    gl.DeleteVertexArrays(1, &screen_vao);
    gl.DeleteBuffers(1, &screen_vbo);
    atlas.reset();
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
    const std::string mesh_vertex(glShaderSource("mesh_vertex"));
    const std::string mesh_fragment(glShaderSource("mesh_fragment"));
    const std::string screen_vertex(glShaderSource("screen_vertex"));
    const std::string screen_fragment(glShaderSource("screen_fragment"));
    solids =
        std::make_unique<GlSolidPass>(gl, link(mesh_vertex.c_str(), mesh_fragment.c_str(), "mesh"));
    const char* names[kScreenKinds] = {"line", "arrow", "marker", "glyph"};
    for (int k = 0; k < kScreenKinds; ++k) {
      const std::string fragment =
          "#version 330 core\n#define KIND " + std::to_string(k) + "\n" + screen_fragment;
      screen_programs[k] = link(screen_vertex.c_str(), fragment.c_str(), names[k]);
      su_viewport[k] = gl.GetUniformLocation(screen_programs[k], "uViewport");
      su_atlas[k] = gl.GetUniformLocation(screen_programs[k], "uAtlas");
    }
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
      const std::string size = std::to_string(frame_width) + " x " + std::to_string(frame_height);
      deleteFramebuffers();
      throw GlError(std::string("renderer: ") + which + " framebuffer incomplete: status " +
                    hex(status) + " at " + size + " with " + std::to_string(samples) +
                    " samples (try a smaller size, fewer --samples or the other --gl backend)");
    }
  }

  void ensureFramebuffers() {
    if (fb_width == frame_width && fb_height == frame_height) return;
    deleteFramebuffers();
    const auto renderbuffer = [&](GLuint& rb, GLenum format, int n) {
      gl.GenRenderbuffers(1, &rb);
      gl.BindRenderbuffer(GL_RENDERBUFFER, rb);
      if (n > 1) {
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, format, frame_width, frame_height);
      } else {
        gl.RenderbufferStorage(GL_RENDERBUFFER, format, frame_width, frame_height);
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
      throw GlError("renderer: cannot allocate a " + std::to_string(frame_width) + " x " +
                    std::to_string(frame_height) + " framebuffer (GL error " + hex(oom) +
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
        throw GlError("renderer: cannot allocate a " + std::to_string(frame_width) + " x " +
                      std::to_string(frame_height) + " framebuffer with " +
                      std::to_string(samples) + " samples (GL error " + hex(err) +
                      "; out of memory? try a smaller size or fewer --samples)");
      }
      checkFramebuffer("multisample");
    }
    fb_width = frame_width;
    fb_height = frame_height;
  }

  // Draws the batches whose vertices lie in [begin, end).
  void drawBatches(std::size_t begin, std::size_t end) {
    for (const ScreenBatch& b : screen.batches) {
      if (b.first < begin || b.first >= end) continue;
      const std::size_t k = std::size_t(b.kind);
      gl.UseProgram(screen_programs[k]);
      gl.Uniform2f(su_viewport[k], float(width), float(height));
      if (b.kind == ScreenKind::Glyph) gl.Uniform1i(su_atlas[k], 0);
      gl.DrawArrays(GL_TRIANGLES, GLint(b.first), GLsizei(b.count));
    }
  }

  void uploadScreenVertices() {
    gl.BindBuffer(GL_ARRAY_BUFFER, screen_vbo);
    const std::vector<ScreenVertex>& verts = screen.verts;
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

  void checkList(const DrawList& list) const {
    if (list.width < 1 || list.height < 1 || list.width > max_size || list.height > max_size) {
      throw std::invalid_argument("renderer: image size " + std::to_string(list.width) + " x " +
                                  std::to_string(list.height) + " is out of range (expected 1.." +
                                  std::to_string(max_size) + " in each direction)");
    }
    if (!(list.scale > 0.0f) || !std::isfinite(list.scale)) {
      throw std::invalid_argument("renderer: draw list scale must be a positive number, got " +
                                  std::to_string(list.scale));
    }
  }

  // Makes the context current with framebuffers of the frame's size.
  void beginFrame(int w, int h) {
    frame_width = w;
    frame_height = h;
    context.makeCurrent();
    ensureFramebuffers();
  }

  void render(const DrawList& unfinished_or_finished, Image& out,
              const GlOverlay* overlay = nullptr) {
    const auto t0 = std::chrono::steady_clock::now();
    // A list that has not been through the finishing pass is finished here, as a still.
    std::optional<DrawList> finished_copy;
    const DrawList& list = finishedOrCopy(unfinished_or_finished, finished_copy);
    checkList(list);
    beginFrame(list.width, list.height);
    drawList(list, 0, 0, true);
    runOverlay(overlay);
    endFrame(out, list.transparent || list.background.a < 1.0f, t0);
  }

  // Runs the caller's GL drawing over the whole finished frame.
  void runOverlay(const GlOverlay* overlay) {
    if (!overlay || !*overlay) return;
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    gl.Viewport(0, 0, frame_width, frame_height);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    (*overlay)(gl, frame_width, frame_height);
    checkGl("overlay");
  }

  void render(const Composition& c, Image& out, const GlOverlay* overlay = nullptr) {
    const auto t0 = std::chrono::steady_clock::now();
    if (c.width < 1 || c.height < 1 || c.width > max_size || c.height > max_size)
      throw std::invalid_argument("renderer: composition size " + std::to_string(c.width) + " x " +
                                  std::to_string(c.height) + " is out of range");
    bool translucent = c.transparent || c.background.a < 1.0f;
    for (const CompositionPanel& p : c.panels) {
      if (!p.list.finished.done || p.list.width != p.rect.w || p.list.height != p.rect.h)
        throw std::invalid_argument(
            "renderer: a composition panel must be a finished list of its rectangle's size");
      if (p.rect.x < 0 || p.rect.y < 0 || p.rect.x + p.rect.w > c.width ||
          p.rect.y + p.rect.h > c.height)
        throw std::invalid_argument("renderer: a composition panel lies outside the image");
      checkList(p.list);
      translucent = translucent || p.list.transparent || p.list.background.a < 1.0f;
    }
    if (!c.overlay.finished.done || c.overlay.width != c.width || c.overlay.height != c.height)
      throw std::invalid_argument(
          "renderer: a composition's overlay must be a finished list of the image's size");
    checkList(c.overlay);
    beginFrame(c.width, c.height);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    const Color& bg = c.background;
    if (c.transparent) {
      gl.ClearColor(0, 0, 0, 0);
    } else {
      gl.ClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
    }
    gl.Disable(GL_SCISSOR_TEST);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    for (const CompositionPanel& p : c.panels) drawList(p.list, p.rect.x, p.rect.y, true);
    drawList(c.overlay, 0, 0, false);
    runOverlay(overlay);
    endFrame(out, translucent, t0);
  }

  // Waits for the frame and reads it back into `out`.
  void endFrame(Image& out, bool translucent, std::chrono::steady_clock::time_point t0) {
    gl.Finish();
    checkGl("drawing");
    timings.draw_ms = msSince(t0);

    const auto t1 = std::chrono::steady_clock::now();
    if (out.width != frame_width || out.height != frame_height)
      out = Image(frame_width, frame_height);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, frame_width, frame_height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    checkGl("read-back");
    if (translucent) unpremultiply(out);
    timings.readback_ms = msSince(t1);
  }

  // Draws a finished list into the frame with its top-left pixel at (x, y) (GL row 0 is the top
  // image row): over the list's own background (clear), or over what is there (!clear: a
  // composition's overlay, which has no solids).
  void drawList(const DrawList& list, int x, int y, bool clear) {
    const FinishedPicture& fin = list.finished;
    width = list.width;
    height = list.height;
    scale = list.scale;
    if (!fonts && !fin.labels.empty()) fonts = &defaultFonts();
    const float aspect = float(width) / float(height);
    const Eigen::Matrix4f view_proj = list.camera.projectionMatrix(aspect) * list.camera.view();
    Eigen::Matrix4f flip = Eigen::Matrix4f::Identity();
    flip(1, 1) = -1.0f;
    const Eigen::Matrix4f gl_view_proj = flip * view_proj;

    // Screen-space geometry: depth-tested polylines first, then everything drawn on top.
    screen.clear();
    for (const ScreenPolyline& p : fin.polylines) {
      if (!p.on_top) screen.addPolyline(p);
    }
    screen.closeBatch(ScreenKind::Line);
    const std::size_t depth_tested = screen.verts.size();
    for (const ScreenPolyline& p : fin.polylines) {
      if (p.on_top) screen.addPolyline(p);
    }
    screen.closeBatch(ScreenKind::Line);
    for (const ScreenArrow& a : fin.arrows) screen.addArrow(a);
    screen.closeBatch(ScreenKind::Arrow);
    for (const ScreenMarker& m : fin.markers) screen.addMarker(m);
    screen.closeBatch(ScreenKind::Marker);
    for (const LeaderLine& l : fin.leaders) screen.addLeader(l);
    screen.closeBatch(ScreenKind::Line);
    const std::size_t before_text = screen.verts.size();
    const auto addTexts = [&] {
      for (const FinishedLabel& label : fin.labels) screen.addLabel(label, *atlas, *fonts);
    };
    atlas->beginFrame();
    try {
      addTexts();
    } catch (const AtlasFull&) {
      atlas->reset();
      screen.truncate(before_text);
      try {
        addTexts();
      } catch (const AtlasFull&) {
        throw std::invalid_argument(
            "renderer: the texts of this draw list need more distinct glyphs than the glyph "
            "atlas holds");
      }
    }
    screen.closeBatch(ScreenKind::Glyph);
    atlas->upload();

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
      gl.BindTexture(GL_TEXTURE_2D, atlas->texture());
      gl.Disable(GL_CULL_FACE);
      gl.Enable(GL_BLEND);
      gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    };
    // The solids with the depth-tested lines under and between them, then the translucent
    // solids, into the bound framebuffer (cleared by the caller).
    const auto drawSolids = [&] {
      solids->drawOpaque(list, gl_view_proj);
      screenState();
      gl.Enable(GL_DEPTH_TEST);
      gl.DepthFunc(GL_LEQUAL);
      gl.DepthMask(GL_FALSE);
      drawBatches(0, depth_tested);
      solids->drawTranslucent(list, gl_view_proj);
    };
    const auto clearColorAndDepth = [&] {
      clearColor();
      gl.ClearDepth(1.0);
      gl.DepthMask(GL_TRUE);
      gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    };
    uploadScreenVertices();
    gl.Viewport(x, y, width, height);
    // Clears only the list's rectangle of the frame.
    const auto clearList = [&](auto&& clearing) {
      gl.Enable(GL_SCISSOR_TEST);
      gl.Scissor(x, y, width, height);
      clearing();
      gl.Disable(GL_SCISSOR_TEST);
    };
    if (samples == 1) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
      if (clear) {
        clearList(clearColorAndDepth);
      } else {
        clearList([&] {
          gl.ClearDepth(1.0);
          gl.DepthMask(GL_TRUE);
          gl.Clear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        });
      }
      drawSolids();
    } else {
      // The whole frame single-sampled first (background and depth-tested lines), then the
      // multisampled pass only over the solids' regions (msaa_regions.hpp): clear each region,
      // draw the solids and the depth-tested lines once, scissored to the regions' bounding
      // box, and resolve each region over the single-sampled picture. The multisampled buffer
      // outside the regions is never cleared or resolved, so what is drawn there is discarded.
      gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
      if (clear)
        clearList([&] {
          clearColor();
          gl.Clear(GL_COLOR_BUFFER_BIT);
        });
      screenState();
      gl.Disable(GL_DEPTH_TEST);
      drawBatches(0, depth_tested);
      const std::vector<PixelRect> regions =
          whole_frame_msaa ? std::vector<PixelRect>{{0, 0, width, height}}
                           : solidRegions(list, width, height, 3.0f * scale + 3.0f);
      if (!regions.empty()) {
        int x0 = width, y0 = height, x1 = 0, y1 = 0;  // in the list's pixels
        for (const PixelRect& r : regions) {
          x0 = std::min(x0, r.x), y0 = std::min(y0, r.y);
          x1 = std::max(x1, r.x + r.w), y1 = std::max(y1, r.y + r.h);
        }
        gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
        gl.Enable(GL_SCISSOR_TEST);
        for (const PixelRect& r : regions) {
          gl.Scissor(x + r.x, y + r.y, r.w, r.h);
          clearColorAndDepth();
        }
        gl.Scissor(x + x0, y + y0, x1 - x0, y1 - y0);
        drawSolids();
        gl.Disable(GL_SCISSOR_TEST);
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
        for (const PixelRect& r : regions) {
          const int bx = x + r.x, by = y + r.y;
          gl.BlitFramebuffer(bx, by, bx + r.w, by + r.h, bx, by, bx + r.w, by + r.h,
                             GL_COLOR_BUFFER_BIT, GL_NEAREST);
        }
      }
      gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    }

    // Everything drawn on top (on_top lines, arrows over the solids, markers, labels).
    screenState();
    gl.Disable(GL_DEPTH_TEST);
    drawBatches(depth_tested, screen.verts.size());
    gl.DepthMask(GL_TRUE);
    solids->endFrame();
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
void GlRenderer::render(const Composition& composition, Image& out) {
  impl_->render(composition, out);
}
void GlRenderer::render(const Composition& composition, Image& out, const GlOverlay& overlay) {
  impl_->render(composition, out, &overlay);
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
