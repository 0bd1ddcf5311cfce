#include "app/viewer/hud.hpp"

#include <imgui.h>

#include <cstdio>

namespace kinviz {

std::vector<std::string> hudLines(const Model& model, const Data& data) {
  std::vector<std::string> lines;
  char buf[256];
  std::snprintf(buf, sizeof buf, "t = %.3f s", data.time);
  lines.emplace_back(buf);
  for (std::size_t i = 0; i < model.coordinates.size() && i < data.q.size(); ++i) {
    const Jet& q = data.q[i];
    std::snprintf(buf, sizeof buf, "%s  q %+.4f  q' %+.4f  q'' %+.4f",
                  model.coordinates[i].name.c_str(), q.v, q.d, q.dd);
    lines.emplace_back(buf);
  }
  return lines;
}

Hud::Hud(float scale, bool dark) : scale_(scale), session_(15.0f * scale, dark) {}

void Hud::render(render::GlRenderer& renderer, const render::DrawList& list, const Model& model,
                 const Data& data, render::Image& out) {
  session_.activate();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(list.width), float(list.height));
  io.DeltaTime = 1.0f / 60.0f;
  io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  // A new auto-sized window is measured during its first frame and shown from the second.
  for (int pass = 0; pass < (first_frame_ ? 2 : 1); ++pass) {
    ImGui::NewFrame();
    const float margin = 12.0f * scale_;
    ImGui::SetNextWindowPos(ImVec2(margin, margin), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.78f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8.0f * scale_, 6.0f * scale_));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 4.0f * scale_);
    ImGui::Begin("hud", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
    for (const std::string& line : hudLines(model, data)) ImGui::TextUnformatted(line.c_str());
    ImGui::End();
    ImGui::PopStyleVar(2);
    ImGui::Render();
  }
  first_frame_ = false;
  const ImDrawData* draw_data = ImGui::GetDrawData();
  renderer.render(list, out, [&](const render::GlFunctions& gl, int w, int h) {
    gl_.draw(gl, *draw_data, w, h);
  });
}

}  // namespace kinviz
