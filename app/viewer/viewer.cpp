#include "app/viewer/viewer.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/cli/args.hpp"
#include "app/io/scene_source.hpp"
#include "app/viewer/imgui_gl.hpp"
#include "app/viewer/side_panel_plot.hpp"
#include "app/viewer/view_args.hpp"
#include "app/viewer/viewer_sequence.hpp"

namespace kinviz {

namespace {

std::string sceneStem(const std::string& scene) {
  return std::filesystem::path(scene).stem().string();
}

}  // namespace

// The panel's ImGui context and its GL pass (objects in the renderer's context).
struct ViewerCore::Gui {
  explicit Gui(bool dark) : session(15.0f, dark) {}
  ImGuiSession session;
  ImGuiGl gl;
};

ViewerCore::ViewerCore(ViewerOptions options)
    : options_(std::move(options)),
      base_(loadScene(options_.scene, parseOverrides(options_.sets))),
      scene_(base_),
      data_(base_.model) {
  if (options_.width < 16 || options_.height < 16 || options_.width > 8192 ||
      options_.height > 8192)
    throw UsageError("view: the window size must be between 16x16 and 8192x8192, got " +
                     std::to_string(options_.width) + "x" + std::to_string(options_.height));
  if (options_.out_dir.empty()) options_.out_dir = "out/" + sceneStem(options_.scene);
  state_ = initialSidePanelState(base_, options_.view);
  if (options_.start_time)
    state_.time = std::clamp(*options_.start_time, base_.model.start_time, base_.model.end_time);
  state_.playing = options_.playing;
  for (const std::string& q : options_.plot)
    state_.plot.quantities += (state_.plot.quantities.empty() ? "" : ",") + q;
  state_.plot.shown = !options_.plot.empty();
  state_.plot.under = options_.plot_under;
  syncPlotField(state_.plot);
  renderer_ = std::make_unique<render::GlRenderer>(options_.renderer);
  gui_ = std::make_unique<Gui>(options_.view.theme == render::Theme::Dark);
  rebuildScene();
  // A bad --plot is a usage error of the command line, not a message in the panel.
  rebuildPlot(true);
  view_->setOptions(screenView());
}

ViewerCore::~ViewerCore() {
  if (sequence_ && sequence_->pipeline) {
    try {
      sequence_->pipeline->finish();
    } catch (const std::exception&) {
      // the viewer is closing; a failed sequence was already reported when it failed
    }
  }
}

void ViewerCore::queue(const InputEvent& event) {
  pending_.push_back(event);
}
void ViewerCore::mouseMove(float x, float y) {
  queue({InputEvent::Kind::Move, x, y, 0, false, 0});
}
void ViewerCore::mouseButton(int button, bool down) {
  queue({InputEvent::Kind::Button, 0, 0, button, down, 0});
}
void ViewerCore::mouseWheel(float steps) {
  queue({InputEvent::Kind::Wheel, 0, 0, 0, false, steps});
}
void ViewerCore::key(int imgui_key, bool down) {
  queue({InputEvent::Kind::Key, 0, 0, imgui_key, down, 0});
}
void ViewerCore::textInput(const std::string& utf8) {
  queue({InputEvent::Kind::Text, 0, 0, 0, false, 0, utf8});
}
bool ViewerCore::wantsTextInput() const {
  gui_->session.activate();
  return ImGui::GetIO().WantTextInput;
}

void ViewerCore::resize(int width, int height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw UsageError("view: frame size must be between 16x16 and 8192x8192, got " +
                     std::to_string(width) + "x" + std::to_string(height));
  options_.width = width;
  options_.height = height;
  picture_.reset();
  if (view_) {
    rebuildPlot();
    view_->setOptions(screenView());
  }
}

render::ViewOptions ViewerCore::screenView() const {
  render::ViewOptions v = exportView();
  if (plot_) {
    v.width = plot_->mechanismRect().w;
    v.height = plot_->mechanismRect().h;
  } else {
    // Centre the picture in the part of the frame the panel leaves free.
    v.pan.x() -= double(kPanelWidth) / double(options_.height);
  }
  return v;
}

render::ViewOptions ViewerCore::exportView() const {
  render::ViewOptions v = state_.view;
  v.width = options_.width;
  v.height = options_.height;
  return v;
}

void ViewerCore::rebuildScene() {
  picture_.reset();
  Scene next = applyOverrides(base_, state_.overrides);
  const render::ViewOptions v = screenView();
  std::unique_ptr<render::SceneView> view;
  try {
    scene_ = std::move(next);
    view_.reset();
    view = std::make_unique<render::SceneView>(scene_, v);
    data_ = Data(scene_.model);
    evaluate(scene_.model, data_, state_.time);
  } catch (const LoopError& e) {
    // The held value leaves the mechanism unable to close: release the holds and say so.
    message(std::string("cannot hold that value: ") + e.what());
    for (CoordinateOverride& o : state_.overrides) o.enabled = false;
    scene_ = applyOverrides(base_, state_.overrides);
    view = std::make_unique<render::SceneView>(scene_, v);
    data_ = Data(scene_.model);
    evaluate(scene_.model, data_, state_.time);
  }
  view_ = std::move(view);
  // The series belong to the scene as shown (with its held coordinates): sampled again.
  plot_model_.reset();
  if (plot_) rebuildPlot();
}

void ViewerCore::message(const std::string& line) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
  state_.messages.push_back(line);
  if (state_.messages.size() > 3) state_.messages.erase(state_.messages.begin());
}

void ViewerCore::applyInput() {
  ImGuiIO& io = ImGui::GetIO();
  bool changed[3] = {false, false, false};
  keys_down_.resize(ImGuiKey_COUNT, false);
  std::vector<bool> key_changed(ImGuiKey_COUNT, false);
  std::size_t used = 0;
  for (; used < pending_.size(); ++used) {
    const InputEvent& e = pending_[used];
    if (e.kind == InputEvent::Kind::Move) {
      io.MousePos = ImVec2(e.x, e.y);
    } else if (e.kind == InputEvent::Kind::Wheel) {
      io.MouseWheel += e.wheel;
    } else if (e.kind == InputEvent::Kind::Text) {
      io.AddInputCharactersUTF8(e.text.c_str());
    } else if (e.kind == InputEvent::Kind::Key) {
      if (e.button < 0 || e.button >= ImGuiKey_COUNT) continue;
      if (key_changed[std::size_t(e.button)]) break;  // its next transition: next frame
      key_changed[std::size_t(e.button)] = true;
      keys_down_[std::size_t(e.button)] = e.down;
    } else if (e.button >= 0 && e.button < 3) {
      if (changed[e.button]) break;  // the next transition of this button: next frame
      changed[e.button] = true;
      mouse_down_[e.button] = e.down;
    }
  }
  pending_.erase(pending_.begin(), pending_.begin() + long(used));
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = mouse_down_[b];
  for (int k = 0; k < ImGuiKey_COUNT; ++k) io.KeysDown[k] = keys_down_[std::size_t(k)];
}

const render::Image& ViewerCore::frame(double dt) {
  gui_->session.activate();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(options_.width), float(options_.height));
  io.DeltaTime = float(std::clamp(dt, 1e-4, 0.25));
  applyInput();
  ImGui::NewFrame();
  const SidePanelChanges changes = drawSidePanel(scene_, data_, state_);
  // A press in the plot scrubs the time; the camera has the mouse elsewhere.
  const ScrubResult scrub = plot_ ? scrubPlot(*plot_, scrub_, state_) : ScrubResult{};
  const bool camera = !scrub.mouse && handleCameraMouse(state_);
  ImGui::Render();
  const bool played = advancePlayback(scene_, dt, state_);
  if (changes.overrides) {
    label_history_ = {};
    rebuildScene();
  }
  if (changes.plot) {
    rebuildPlot();
    scrub_ = {};
  }
  if (!changes.overrides && (changes.view || camera || changes.plot)) {
    // A change made in the panel (reset view, layers, size, plot) starts the labels afresh; a
    // mouse orbit keeps them gliding from frame to frame.
    if (changes.view || changes.plot) label_history_ = {};
    view_->setOptions(screenView());
  }
  if (changes.time || played || changes.overrides || scrub.time)
    evaluate(scene_.model, data_, state_.time);
  runRequests();
  stepSequence();

  // data_ is the one evaluation of this frame: the panel's readout, the draw list. A frame in
  // which nothing the picture shows changed draws the last finished picture again: its labels
  // stay exactly where they are (a label placed anew could still try another spot).
  const bool same = picture_ && !changes.any() && !camera && !played && !scrub.time;
  if (!same) {
    picture_ = view_->build(data_);
    render::finishPicture(*picture_, &label_history_);
  }
  render::DrawList list = *picture_;
  const ImDrawData* draw_data = ImGui::GetDrawData();
  const render::GlOverlay panel = [&](const render::GlFunctions& gl, int w, int h) {
    gui_->gl.draw(gl, *draw_data, w, h);
  };
  if (plot_) {
    // The render's plot panel: the same finished plot, the cursor at the viewer's time.
    renderer_->render(plot_->compose(std::move(list), state_.time), image_, panel);
  } else {
    renderer_->render(list, image_, panel);
  }
  ++frames_;
  return image_;
}

std::string ViewerCore::stateDump() const {
  std::ostringstream os;
  const render::Layers& L = state_.view.layers;
  os << "scene=" << scene_.name << "\n"
     << "time=" << exactNumber(state_.time) << "\n"
     << "playing=" << state_.playing << "\n"
     << "speed=" << exactNumber(state_.speed) << "\n"
     << "loop=" << state_.loop << "\n"
     << "frames=" << frames_ << "\n"
     << "size=" << options_.width << "x" << options_.height << "\n";
  for (const render::LayerInfo& l : render::layerTable())
    os << "layer." << l.name << "=" << L.*l.member << "\n";
  os << "orbit=" << exactNumber(state_.view.orbit_azimuth_deg) << ","
     << exactNumber(state_.view.orbit_elevation_deg) << "\n"
     << "zoom=" << exactNumber(state_.view.zoom) << "\n"
     << "pan=" << exactNumber(state_.view.pan.x()) << "," << exactNumber(state_.view.pan.y())
     << "\n";
  for (std::size_t i = 0; i < state_.overrides.size(); ++i)
    if (state_.overrides[i].enabled)
      os << "hold." << base_.model.coordinates[i].name << "="
         << exactNumber(state_.overrides[i].value) << "\n";
  os << "plot=" << (plot_ ? state_.plot.quantities : "") << "\n"
     << "plot.under=" << state_.plot.under << "\n";
  if (plot_) {
    const render::PanelRect& r = plot_->plotRect();
    const render::PlotArea& a = plot_->area();
    os << "plot.rect=" << r.x << "," << r.y << "," << r.w << "," << r.h << "\n"
       << "plot.area=" << a.x0 << "," << a.y0 << "," << a.x1 << "," << a.y1 << "\n"
       << "plot.x_range=" << exactNumber(a.xlo) << "," << exactNumber(a.xhi) << "\n"
       << "plot.samplings=" << plot_samplings_ << "\n";
  }
  for (const auto& [name, r] : state_.widgets)
    os << "widget." << name << "=" << r.x0 << "," << r.y0 << "," << r.x1 << "," << r.y1 << "\n";
  return os.str();
}

}  // namespace kinviz
