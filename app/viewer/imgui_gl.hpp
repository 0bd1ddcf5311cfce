#pragma once
// Dear ImGui on the project's own GL layer: an ImGui context with DejaVu Sans, and a small GL
// pass that draws its ImDrawData into the renderer's offscreen frame (a GlOverlay). Debian's
// imgui_impl_opengl3 is not used: it loads GL through libGL, which does not reach an OSMesa
// context.

#include <memory>
#include <string>

struct ImDrawData;
struct ImGuiContext;

namespace kinviz {
namespace render {
struct GlFunctions;
}

/// An ImGui context of its own (no imgui.ini written), its font atlas built, made current by
/// activate(). Destroys the context on destruction.
class ImGuiSession {
 public:
  /// font_px: DejaVu Sans size in pixels (the built-in ImGui font if DejaVu is not installed);
  /// dark: ImGui's dark colour style, else the light one.
  explicit ImGuiSession(float font_px = 15.0f, bool dark = false);
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;

  /// Makes this context the current ImGui context.
  void activate() const;
  /// The ImGui context.
  ImGuiContext* context() const { return context_; }
  /// The font file in use, or empty for ImGui's built-in font.
  const std::string& fontFile() const { return font_file_; }

 private:
  ImGuiContext* context_ = nullptr;
  std::string font_file_;
};

/// GL objects (program, buffers, font texture) to draw ImDrawData. They are created on the
/// first draw() in the GL context current then and belong to it (freed with it): keep one
/// ImGuiGl per GlRenderer and draw only from that renderer's overlays.
class ImGuiGl {
 public:
  ImGuiGl();
  ~ImGuiGl();
  ImGuiGl(const ImGuiGl&) = delete;
  ImGuiGl& operator=(const ImGuiGl&) = delete;

  /// Draws `data` (its display rectangle scaled to width x height pixels) with the font atlas
  /// of the current ImGui context. Call inside a GlOverlay; throws render::GlError when the
  /// shaders do not compile.
  void draw(const render::GlFunctions& gl, const ImDrawData& data, int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kinviz
