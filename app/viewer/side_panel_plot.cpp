#include "app/viewer/side_panel_plot.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace kinviz {

namespace {

// Names a user most often plots: each coordinate and its rate, each point's position.
std::vector<std::string> suggestions(const Model& m) {
  std::vector<std::string> out;
  for (const Coordinate& c : m.coordinates) {
    out.push_back("coordinates." + c.name + ".q");
    out.push_back("coordinates." + c.name + ".qd");
  }
  for (const Point& p : m.points) {
    out.push_back("points." + p.name + ".position.x");
    out.push_back("points." + p.name + ".position.y");
  }
  return out;
}

}  // namespace

void syncPlotField(PlotChoice& plot) {
  plot.edit.fill('\0');
  const std::size_t n = std::min(plot.quantities.size(), plot.edit.size() - 1);
  std::memcpy(plot.edit.data(), plot.quantities.data(), n);
}

bool drawPlotTab(const Scene& scene, SidePanelState& state) {
  PlotChoice& plot = state.plot;
  bool changed = false;
  if (ImGui::Checkbox("show plot", &plot.shown)) changed = true;
  recordWidget(state, "plot.shown");
  ImGui::SameLine();
  if (ImGui::Checkbox("under the picture", &plot.under)) changed = plot.shown;
  recordWidget(state, "plot.under");
  if (ImGui::InputText("quantities", plot.edit.data(), plot.edit.size(),
                       ImGuiInputTextFlags_EnterReturnsTrue)) {
    plot.quantities = plot.edit.data();
    plot.shown = !plot.quantities.empty();
    changed = true;
  }
  recordWidget(state, "plot.quantities");
  if (ImGui::BeginCombo("add", "a quantity...")) {
    for (const std::string& name : suggestions(scene.model)) {
      if (ImGui::Selectable(name.c_str(), false)) {
        plot.quantities += (plot.quantities.empty() ? "" : ",") + name;
        syncPlotField(plot);
        plot.shown = true;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  recordWidget(state, "plot.add");
  ImGui::TextWrapped(
      "Names as in 'kinviz eval SCENE --csv', comma-separated (Enter applies). Click or drag in "
      "the plot to set the time; it pauses playback.");
  return changed;
}

}  // namespace kinviz
