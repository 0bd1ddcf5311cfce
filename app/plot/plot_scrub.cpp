#include "app/plot/plot_scrub.hpp"

#include <imgui.h>

namespace kinviz {

namespace {

bool inside(const render::PanelRect& r, const ImVec2& p) {
  return p.x >= float(r.x) && p.x < float(r.x + r.w) && p.y >= float(r.y) && p.y < float(r.y + r.h);
}

}  // namespace

ScrubResult scrubPlot(const PlotPanel& plot, PlotScrub& scrub, SidePanelState& state) {
  ScrubResult r;
  const ImGuiIO& io = ImGui::GetIO();
  if (!plot.model().x_is_time) {
    scrub.active = false;
    return r;
  }
  const bool over = !io.WantCaptureMouse && inside(plot.plotRect(), io.MousePos);
  if (!scrub.active && over && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    scrub.active = true;
    state.playing = false;
  }
  if (scrub.active && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) scrub.active = false;
  if (scrub.active) {
    const double t = plot.timeAt(io.MousePos.x);
    r.time = t != state.time;
    state.time = t;
  }
  r.mouse = scrub.active || (over && !ImGui::IsAnyMouseDown());
  return r;
}

}  // namespace kinviz
