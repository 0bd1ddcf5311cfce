#pragma once
// The heads-up display of `render --hud` and `figure --hud`: a small Dear ImGui overlay with
// the time and each coordinate's q, q', q'', drawn into the exported frame by the GL renderer.

#include <string>
#include <vector>

#include "app/viewer/imgui_gl.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "render/backends/gl/gl_renderer.hpp"

namespace kinviz {

/// The HUD's text lines for evaluated data: "t = 1.250 s", then "q1  q 0.5000  q' ...".
std::vector<std::string> hudLines(const Model& model, const Data& data);

/// Draws frames with the HUD over them. Keep one Hud per GlRenderer (its GL objects live in
/// that renderer's context).
class Hud {
 public:
  /// scale: print scale (text size and margins); dark: colours for the dark theme.
  explicit Hud(float scale = 1.0f, bool dark = false);

  /// Renders `list` into `out` with the HUD of `data` in its top-left corner.
  void render(render::GlRenderer& renderer, const render::DrawList& list, const Model& model,
              const Data& data, render::Image& out);

 private:
  float scale_;
  bool first_frame_ = true;
  ImGuiSession session_;
  ImGuiGl gl_;
};

}  // namespace kinviz
