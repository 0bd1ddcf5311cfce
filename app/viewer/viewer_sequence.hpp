#pragma once
// The "Render sequence" a ViewerCore (viewer.hpp) runs: its own copy of the scene, view, label
// history and plot panel, and the frame pipeline it writes into. Internal to app/viewer/:
// viewer_exports.cpp starts and steps it, viewer.cpp owns it.

#include <memory>
#include <optional>
#include <string>

#include "app/commands/frame_pipeline.hpp"
#include "app/viewer/viewer.hpp"

namespace kinviz {

// A "Render sequence" in progress: a few frames per viewer frame into a frame pipeline.
struct ViewerCore::Sequence {
  Scene scene;
  std::unique_ptr<render::SceneView> view;
  std::optional<Data> data;       ///< the frame being written, evaluated once
  render::LabelHistory history;   ///< label placement from frame to frame, as `kinviz render`
  std::optional<PlotPanel> plot;  ///< the plot panel, when the viewer shows one
  std::unique_ptr<FramePipeline> pipeline;
  std::string dir, command;
  double fps = 30;
  int next = 0, total = 0;
};

}  // namespace kinviz
