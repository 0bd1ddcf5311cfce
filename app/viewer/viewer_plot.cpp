#include "app/viewer/viewer.hpp"

#include <exception>
#include <string>

namespace kinviz {

PlotPanelRequest ViewerCore::plotRequest(bool on_screen) const {
  PlotPanelRequest r;
  r.y = quantityList({state_.plot.quantities}, "plot");
  r.placement = state_.plot.under ? render::PlotPlacement::Under : render::PlotPlacement::Beside;
  if (on_screen) r.reserved_right = int(kPanelWidth);
  return r;
}

void ViewerCore::rebuildPlot(bool strict) {
  plot_.reset();
  if (!state_.plot.shown || state_.plot.quantities.empty()) {
    state_.plot.shown = false;
    return;
  }
  const render::ViewOptions v = exportView();
  try {
    const PlotPanelRequest request = plotRequest(true);
    if (!plot_model_ || plot_model_of_ != state_.plot.quantities) {
      plot_model_.reset();
      plot_model_ = PlotPanel::sample(scene_, request);
      plot_model_of_ = state_.plot.quantities;
      ++plot_samplings_;
    }
    plot_.emplace(*plot_model_, request, options_.width, options_.height, v.scale, v.theme,
                  v.transparent);
  } catch (const std::exception& e) {
    if (strict) throw;
    message(std::string("no plot: ") + e.what());
    state_.plot.shown = false;
    plot_.reset();
  }
}

}  // namespace kinviz
