#include "app/viewer/imgui_gl.hpp"

#include <imgui.h>

#include <cstdint>
#include <string>

#include "render/backends/gl/gl_context.hpp"
#include "render/backends/gl/gl_loader.hpp"
#include "render/text/font.hpp"

namespace kinviz {

// ---------------------------------------------------------------------------------------------
// ImGuiSession
// ---------------------------------------------------------------------------------------------

ImGuiSession::ImGuiSession(float font_px, bool dark) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  // Keys arrive as ImGuiKey_ values (the viewer maps the window's keys): KeysDown[k] is key k.
  for (int k = 0; k < ImGuiKey_COUNT; ++k) io.KeyMap[k] = k;
  if (dark) {
    ImGui::StyleColorsDark();
  } else {
    ImGui::StyleColorsLight();
  }
  try {
    font_file_ = render::findFontFile("DejaVuSans.ttf");
  } catch (const std::exception&) {
    font_file_.clear();  // ImGui's built-in font then
  }
  if (!font_file_.empty() && !io.Fonts->AddFontFromFileTTF(font_file_.c_str(), font_px))
    font_file_.clear();
  if (font_file_.empty()) io.Fonts->AddFontDefault();
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the atlas (NewFrame needs it)
  if (previous) ImGui::SetCurrentContext(previous);
}

ImGuiSession::~ImGuiSession() {
  ImGui::DestroyContext(context_);
}

void ImGuiSession::activate() const {
  ImGui::SetCurrentContext(context_);
}

// ---------------------------------------------------------------------------------------------
// ImGuiGl
// ---------------------------------------------------------------------------------------------

namespace {

constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 aPosition;
layout(location = 1) in vec2 aUv;
layout(location = 2) in vec4 aColor;
uniform vec2 uOrigin;    // ImGui display position
uniform vec2 uScale;     // framebuffer pixels per ImGui unit
uniform vec2 uViewport;  // framebuffer size
out vec2 vUv;
out vec4 vColor;
void main() {
  // ImGui's y points down; GL row 0 is the top image row, so no flip.
  vec2 px = (aPosition - uOrigin) * uScale;
  gl_Position = vec4(px / uViewport * 2.0 - 1.0, 0.0, 1.0);
  vUv = aUv;
  vColor = aColor;
}
)";

constexpr const char* kFragment = R"(#version 330 core
in vec2 vUv;
in vec4 vColor;
uniform sampler2D uTexture;
uniform vec4 uClip;  // x0, y0, x1, y1 in framebuffer pixels, rows top-down
out vec4 fragColor;
void main() {
  if (gl_FragCoord.x < uClip.x || gl_FragCoord.y < uClip.y || gl_FragCoord.x >= uClip.z ||
      gl_FragCoord.y >= uClip.w)
    discard;
  vec4 c = vColor * texture(uTexture, vUv);
  fragColor = vec4(c.rgb * c.a, c.a);  // premultiplied, as the renderer blends
}
)";

}  // namespace

struct ImGuiGl::Impl {
  const render::GlFunctions* gl = nullptr;  ///< the table the objects were created with
  GLuint program = 0, vao = 0, vbo = 0, ibo = 0, texture = 0;
  GLint u_origin = -1, u_scale = -1, u_viewport = -1, u_texture = -1, u_clip = -1;
  const ImFontAtlas* atlas = nullptr;  ///< the atlas uploaded into `texture`
  int atlas_w = 0, atlas_h = 0;

  GLuint compile(GLenum type, const char* source) {
    const GLuint s = gl->CreateShader(type);
    gl->ShaderSource(s, 1, &source, nullptr);
    gl->CompileShader(s);
    GLint ok = 0;
    gl->GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[1024] = {0};
      gl->GetShaderInfoLog(s, sizeof log, nullptr, log);
      gl->DeleteShader(s);
      throw render::GlError(std::string("ImGui GL pass: shader does not compile: ") + log);
    }
    return s;
  }

  void create(const render::GlFunctions& table) {
    gl = &table;
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertex);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragment);
    program = gl->CreateProgram();
    gl->AttachShader(program, vs);
    gl->AttachShader(program, fs);
    gl->LinkProgram(program);
    gl->DeleteShader(vs);
    gl->DeleteShader(fs);
    GLint ok = 0;
    gl->GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[1024] = {0};
      gl->GetProgramInfoLog(program, sizeof log, nullptr, log);
      throw render::GlError(std::string("ImGui GL pass: program does not link: ") + log);
    }
    u_origin = gl->GetUniformLocation(program, "uOrigin");
    u_scale = gl->GetUniformLocation(program, "uScale");
    u_viewport = gl->GetUniformLocation(program, "uViewport");
    u_texture = gl->GetUniformLocation(program, "uTexture");
    u_clip = gl->GetUniformLocation(program, "uClip");
    gl->GenVertexArrays(1, &vao);
    gl->GenBuffers(1, &vbo);
    gl->GenBuffers(1, &ibo);
    gl->BindVertexArray(vao);
    gl->BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    gl->EnableVertexAttribArray(0);
    gl->EnableVertexAttribArray(1);
    gl->EnableVertexAttribArray(2);
    const auto stride = GLsizei(sizeof(ImDrawVert));
    gl->VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<void*>(offsetof(ImDrawVert, pos)));
    gl->VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<void*>(offsetof(ImDrawVert, uv)));
    gl->VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                            reinterpret_cast<void*>(offsetof(ImDrawVert, col)));
    gl->BindVertexArray(0);
    gl->GenTextures(1, &texture);
  }

  // Uploads the current ImGui context's font atlas when it is not the one in `texture`.
  void uploadAtlas() {
    ImFontAtlas* fonts = ImGui::GetIO().Fonts;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    if (fonts != atlas || w != atlas_w || h != atlas_h) {
      gl->ActiveTexture(GL_TEXTURE0);
      gl->BindTexture(GL_TEXTURE_2D, texture);
      gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      gl->PixelStorei(GL_UNPACK_ALIGNMENT, 4);
      gl->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
      atlas = fonts;
      atlas_w = w;
      atlas_h = h;
    }
    fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture)));
  }
};

ImGuiGl::ImGuiGl() : impl_(std::make_unique<Impl>()) {}
ImGuiGl::~ImGuiGl() = default;

void ImGuiGl::draw(const render::GlFunctions& gl, const ImDrawData& data, int width, int height) {
  Impl& d = *impl_;
  if (!d.program) d.create(gl);
  d.uploadAtlas();
  if (data.CmdListsCount == 0 || data.DisplaySize.x <= 0 || data.DisplaySize.y <= 0) return;
  const float sx = float(width) / data.DisplaySize.x, sy = float(height) / data.DisplaySize.y;
  gl.UseProgram(d.program);
  gl.Uniform2f(d.u_origin, data.DisplayPos.x, data.DisplayPos.y);
  gl.Uniform2f(d.u_scale, sx, sy);
  gl.Uniform2f(d.u_viewport, float(width), float(height));
  gl.Uniform1i(d.u_texture, 0);
  gl.BindVertexArray(d.vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, d.vbo);
  gl.ActiveTexture(GL_TEXTURE0);
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList* list = data.CmdLists[n];
    gl.BufferData(GL_ARRAY_BUFFER,
                  GLsizeiptr(list->VtxBuffer.Size) * GLsizeiptr(sizeof(ImDrawVert)),
                  list->VtxBuffer.Data, GL_STREAM_DRAW);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  GLsizeiptr(list->IdxBuffer.Size) * GLsizeiptr(sizeof(ImDrawIdx)),
                  list->IdxBuffer.Data, GL_STREAM_DRAW);
    for (int c = 0; c < list->CmdBuffer.Size; ++c) {
      const ImDrawCmd& cmd = list->CmdBuffer[c];
      if (cmd.UserCallback) {
        if (cmd.UserCallback != ImDrawCallback_ResetRenderState) cmd.UserCallback(list, &cmd);
        continue;
      }
      const float x0 = (cmd.ClipRect.x - data.DisplayPos.x) * sx;
      const float y0 = (cmd.ClipRect.y - data.DisplayPos.y) * sy;
      const float x1 = (cmd.ClipRect.z - data.DisplayPos.x) * sx;
      const float y1 = (cmd.ClipRect.w - data.DisplayPos.y) * sy;
      if (x1 <= x0 || y1 <= y0) continue;
      gl.Uniform4f(d.u_clip, x0, y0, x1, y1);
      // Commands recorded before the atlas had its GL texture carry a null id: the font then.
      const auto id = GLuint(reinterpret_cast<std::uintptr_t>(cmd.GetTexID()));
      gl.BindTexture(GL_TEXTURE_2D, id ? id : d.texture);
      gl.DrawElements(GL_TRIANGLES, GLsizei(cmd.ElemCount),
                      sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                      reinterpret_cast<void*>(std::uintptr_t(cmd.IdxOffset) * sizeof(ImDrawIdx)));
    }
  }
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

}  // namespace kinviz
