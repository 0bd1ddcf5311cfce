#include "app/viewer.hpp"

#include <SDL.h>
#include <imgui.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/args.hpp"
#include "app/atomic_file.hpp"
#include "app/frame_count.hpp"
#include "app/frame_pipeline.hpp"
#include "app/imgui_gl.hpp"
#include "app/output_path.hpp"
#include "app/panel_plot.hpp"
#include "app/png.hpp"
#include "app/render_commands.hpp"
#include "app/scene_source.hpp"
#include "app/view_args.hpp"

namespace kinviz {

namespace {

// A value for `--set NAME=VALUE` in plain decimal notation that reads back exactly.
std::string setValue(double v) {
  char buf[400];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  if (ec != std::errc()) return exactNumber(v);
  return std::string(buf, ptr);
}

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
  state_ = initialPanelState(base_, options_.view);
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

PlotPanelRequest ViewerCore::plotRequest(bool on_screen) const {
  PlotPanelRequest r;
  r.y = quantityList({state_.plot.quantities}, "plot");
  r.placement = state_.plot.under ? PlotPlacement::Under : PlotPlacement::Beside;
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

render::ViewOptions ViewerCore::exportView() const {
  render::ViewOptions v = state_.view;
  v.width = options_.width;
  v.height = options_.height;
  return v;
}

void ViewerCore::rebuildScene() {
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
  const PanelChanges changes = drawPanel(scene_, data_, state_);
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

  // data_ is the one evaluation of this frame: the panel's readout, the draw list.
  render::DrawList list = view_->build(data_);
  render::finishPicture(list, &label_history_);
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

std::vector<std::string> ViewerCore::figureCommand(const std::string& png) const {
  std::vector<std::string> w = {"figure", options_.scene, "-o",
                                png,      "--time",       exactNumber(state_.time)};
  w.insert(w.end(),
           {"--size", std::to_string(options_.width) + "x" + std::to_string(options_.height)});
  const render::ViewOptions v = exportView();
  if (v.theme == render::Theme::Dark) w.insert(w.end(), {"--theme", "dark"});
  if (v.transparent) w.push_back("--transparent");
  if (v.projection)
    w.insert(w.end(),
             {"--projection",
              *v.projection == render::Projection::Orthographic ? "orthographic" : "perspective"});
  if (options_.renderer.samples != 4)
    w.insert(w.end(), {"--samples", std::to_string(options_.renderer.samples)});
  if (options_.renderer.backend == render::GlBackend::Egl) w.insert(w.end(), {"--gl", "egl"});
  // The command line's --set options, minus those the sliders now hold, then the holds.
  const Model& m = base_.model;
  for (const std::string& s : options_.sets) {
    const std::string name = s.substr(0, s.find('='));
    const int c = m.coordinateIndex(name);
    const bool held = c >= 0 && std::size_t(c) < state_.overrides.size() &&
                      state_.overrides[std::size_t(c)].enabled;
    if (!held) w.insert(w.end(), {"--set", s});
  }
  for (std::size_t i = 0; i < state_.overrides.size(); ++i) {
    const CoordinateOverride& o = state_.overrides[i];
    const MotionKind k = m.coordinates[i].kind;
    if (o.enabled && k != MotionKind::Solved && k != MotionKind::Linked)
      w.insert(w.end(), {"--set", m.coordinates[i].name + "=" + setValue(o.value)});
  }
  const std::vector<std::string> view_words = viewOptionWords(v);
  w.insert(w.end(), view_words.begin(), view_words.end());
  if (plot_) {
    w.insert(w.end(), {"--plot", state_.plot.quantities});
    if (state_.plot.under) w.push_back("--plot-under");
  }
  return w;
}

std::vector<std::string> ViewerCore::renderCommand(const std::string& dir) const {
  std::vector<std::string> w = figureCommand("");
  // figure SCENE -o PNG --time T ... -> render SCENE -o DIR ...
  w[0] = "render";
  w[3] = dir;
  w.erase(w.begin() + 4, w.begin() + 6);  // --time T
  if (options_.sequence_duration > 0)
    w.insert(w.begin() + 4, {"--duration", exactNumber(options_.sequence_duration)});
  return w;
}

std::string ViewerCore::saveFigure() {
  std::filesystem::create_directories(options_.out_dir);
  char name[64];
  std::snprintf(name, sizeof name, "figure_t%.3f.png", state_.time);
  const std::string png = (std::filesystem::path(options_.out_dir) / name).string();
  const std::vector<std::string> words = figureCommand(png);
  const std::string command = "kinviz " + shellCommand(words);
  message(command);
  const int status = runFigure(std::vector<std::string>(words.begin() + 1, words.end()));
  message(status == 0 ? "wrote " + png : "figure failed (status " + std::to_string(status) + ")");
  return command;
}

bool ViewerCore::sequenceRunning() const {
  return sequence_ != nullptr;
}

void ViewerCore::runRequests() {
  if (state_.save_figure) {
    state_.save_figure = false;
    saveFigure();
  }
  if (state_.render_sequence) {
    state_.render_sequence = false;
    if (sequence_) return;
    auto s = std::make_unique<Sequence>();
    s->scene = scene_;
    s->dir = options_.out_dir;
    s->fps = scene_.fps;
    const double duration = options_.sequence_duration > 0
                                ? options_.sequence_duration
                                : scene_.model.end_time - scene_.model.start_time;
    const std::optional<int> total = animationFrameCount(duration, s->fps);
    if (!total) {
      message("not rendered: more than " + std::to_string(kMaxFrames) +
              " frames (see docs/limits.md)");
      return;
    }
    s->total = *total;
    render::ViewOptions v = exportView();
    if (plot_) {
      // The sequence has the plot panel too, laid out over the whole frame (as `render --plot`).
      try {
        s->plot.emplace(*plot_model_, plotRequest(false), v.width, v.height, v.scale, v.theme,
                        v.transparent);
      } catch (const std::exception& e) {
        message(std::string("not rendered: ") + e.what());
        return;
      }
      v.width = s->plot->mechanismRect().w;
      v.height = s->plot->mechanismRect().h;
    }
    s->view = std::make_unique<render::SceneView>(s->scene, v);
    s->data.emplace(s->scene.model);
    std::filesystem::create_directories(s->dir);
    FramePipelineOptions po;
    po.outputDir = s->dir;
    s->pipeline = std::make_unique<FramePipeline>(po);
    std::vector<std::string> words = renderCommand(s->dir);
    s->command = "kinviz " + shellCommand(words);
    message(s->command);
    sequence_ = std::move(s);
    state_.sequence_progress = 0.0;
  }
}

void ViewerCore::stepSequence() {
  if (!sequence_) return;
  Sequence& s = *sequence_;
  try {
    for (int n = 0; n < 3 && s.next < s.total; ++n, ++s.next) {
      const double t = s.scene.model.start_time + double(s.next) / s.fps;
      evaluate(s.scene.model, *s.data, t);
      render::DrawList list = s.view->build(*s.data);
      render::finishPicture(list, &s.history);
      render::Image frame;
      if (s.plot) {
        renderer_->render(s.plot->compose(std::move(list), t), frame);
      } else {
        renderer_->render(list, frame);
      }
      s.pipeline->push(s.next, std::move(frame));
    }
    state_.sequence_progress = double(s.next) / double(s.total);
    if (s.next >= s.total) {
      s.pipeline->finish();
      message("wrote " + std::to_string(s.total) + " frames to " + s.dir);
      sequence_.reset();
      state_.sequence_progress = -1.0;
    }
  } catch (const std::exception& e) {
    message(std::string("render sequence failed: ") + e.what());
    sequence_.reset();
    state_.sequence_progress = -1.0;
  }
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
    const PlotArea& a = plot_->area();
    os << "plot.rect=" << r.x << "," << r.y << "," << r.w << "," << r.h << "\n"
       << "plot.area=" << a.x0 << "," << a.y0 << "," << a.x1 << "," << a.y1 << "\n"
       << "plot.x_range=" << exactNumber(a.xlo) << "," << exactNumber(a.xhi) << "\n"
       << "plot.samplings=" << plot_samplings_ << "\n";
  }
  for (const auto& [name, r] : state_.widgets)
    os << "widget." << name << "=" << r.x0 << "," << r.y0 << "," << r.x1 << "," << r.y1 << "\n";
  return os.str();
}

// ---------------------------------------------------------------------------------------------
// The window
// ---------------------------------------------------------------------------------------------

namespace {

struct SdlWindow {
  SDL_Window* window = nullptr;
  SdlWindow(const std::string& title, int w, int h) {
    // The window surface must be plain X11 memory: SDL's default GL-accelerated surface would
    // load the window system's GL next to the offscreen one (and crashes with OSMesa).
    SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
    if (SDL_Init(SDL_INIT_VIDEO) != 0)
      throw std::runtime_error(std::string("view: cannot open a window: ") + SDL_GetError() +
                               " (no display? run it under Xvfb, see docs/viewer.md)");
    window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, w, h,
                              SDL_WINDOW_RESIZABLE);
    if (!window) {
      const std::string why = SDL_GetError();
      SDL_Quit();
      throw std::runtime_error("view: cannot create the window: " + why);
    }
  }
  ~SdlWindow() {
    SDL_DestroyWindow(window);
    SDL_Quit();
  }
  // Copies the finished frame into the window.
  void show(const render::Image& image) {
    SDL_Surface* target = SDL_GetWindowSurface(window);
    if (!target)
      throw std::runtime_error(std::string("view: no window surface: ") + SDL_GetError());
    SDL_Surface* src = SDL_CreateRGBSurfaceWithFormatFrom(
        const_cast<std::uint8_t*>(image.rgba.data()), image.width, image.height, 32,
        image.width * 4, SDL_PIXELFORMAT_RGBA32);
    if (!src)
      throw std::runtime_error(std::string("view: cannot wrap the frame: ") + SDL_GetError());
    SDL_SetSurfaceBlendMode(src, SDL_BLENDMODE_NONE);
    SDL_BlitSurface(src, nullptr, target, nullptr);
    SDL_FreeSurface(src);
    SDL_UpdateWindowSurface(window);
  }
};

// The ImGuiKey_ of a window key the panel's text fields use, or -1.
int imguiKey(SDL_Keycode k) {
  switch (k) {
    case SDLK_TAB:
      return ImGuiKey_Tab;
    case SDLK_LEFT:
      return ImGuiKey_LeftArrow;
    case SDLK_RIGHT:
      return ImGuiKey_RightArrow;
    case SDLK_UP:
      return ImGuiKey_UpArrow;
    case SDLK_DOWN:
      return ImGuiKey_DownArrow;
    case SDLK_HOME:
      return ImGuiKey_Home;
    case SDLK_END:
      return ImGuiKey_End;
    case SDLK_DELETE:
      return ImGuiKey_Delete;
    case SDLK_BACKSPACE:
      return ImGuiKey_Backspace;
    case SDLK_RETURN:
      return ImGuiKey_Enter;
    case SDLK_KP_ENTER:
      return ImGuiKey_KeyPadEnter;
    case SDLK_ESCAPE:
      return ImGuiKey_Escape;
    default:
      return -1;
  }
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error("view: cannot write " + path);
}

}  // namespace

int runView(const std::vector<std::string>& words) {
  Args args(
      "kinviz view SCENE [--size WxH] [--time T] [--play] [--theme light|dark] [--projection P] "
      "[--set NAME=VALUE] [--plot Q1,Q2 [--plot-under]] [--screenshot FILE.png] [--state FILE] "
      "[--exit-after-frames N]");
  args.option("size", "window size WxH in pixels (default 1100x680)")
      .option("time", "initial time (default: the scene's start)")
      .flag("play", "start playing")
      .option("set", "override a parameter or a coordinate's motion: NAME=VALUE", true)
      .option("o", "folder for saved figures and sequences (default out/SCENE)")
      .option("screenshot", "write the last frame to this PNG file on exit")
      .option("state", "write the viewer state (key=value lines) to this file on exit")
      .option("duration", "seconds of motion the Render sequence button renders (default: all)")
      .option("exit-after-frames", "quit after N frames (scripts and tests)");
  declareStyleOptions(args);
  declareViewOptions(args);
  declarePlotPanelOptions(args);
  try {
    args.parse(words);
    if (args.helpRequested()) {
      std::cout << args.help()
                << "Opens an interactive window. Mouse: left-drag orbit, right/middle-drag pan, "
                   "wheel zoom;\nin the plot panel (--plot, or the Plot tab) a click or drag sets "
                   "the time.\n"
                   "Keys: space play/pause, Home reset view, q or Esc quit.\n";
      return 0;
    }
    if (args.positional().size() != 1) throw UsageError("view needs exactly one SCENE");
    ViewerOptions vo;
    vo.scene = args.positional()[0];
    vo.sets = args.all("set");
    if (const auto size = args.get("size"))
      std::tie(vo.width, vo.height) = parseSize(*size, "size");
    applyStyleOptions(args, vo.view, vo.renderer);
    applyViewOptions(args, vo.view);
    vo.start_time = args.number("time");
    vo.playing = args.has("play");
    vo.out_dir = args.get("o").value_or("");
    if (args.has("o")) checkOutputFolder(vo.out_dir, "o");
    vo.sequence_duration = args.number("duration", 0.0, kMaxDuration, true).value_or(0);
    const PlotPanelRequest plot = plotPanelRequest(args);
    vo.plot = plot.y;
    vo.plot_under = plot.placement == PlotPlacement::Under;
    const std::optional<int> exit_after = args.integer("exit-after-frames");
    if (exit_after && *exit_after < 1)
      throw UsageError("option --exit-after-frames: " + std::to_string(*exit_after) +
                       " is out of range, expected at least 1");

    ViewerCore core(vo);
    // SDL turns SIGINT and SIGTERM into a quit event (a clean exit that removes temporaries)
    // only when they have their default action: hand them back from app/temp_cleanup.
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    SdlWindow window("kinviz view " + core.scene().name, vo.width, vo.height);
    bool running = true;
    auto last = std::chrono::steady_clock::now();
    while (running) {
      SDL_Event e;
      while (SDL_PollEvent(&e)) {
        switch (e.type) {
          case SDL_QUIT:
            running = false;
            break;
          case SDL_TEXTINPUT:
            core.textInput(e.text.text);
            break;
          case SDL_KEYUP:
            if (const int k = imguiKey(e.key.keysym.sym); k >= 0) core.key(k, false);
            break;
          case SDL_KEYDOWN:
            if (const int k = imguiKey(e.key.keysym.sym); k >= 0) core.key(k, true);
            // While a text field has the keyboard the keys type (Esc leaves the field).
            if (core.wantsTextInput()) break;
            if (e.key.keysym.sym == SDLK_q || e.key.keysym.sym == SDLK_ESCAPE) running = false;
            if (e.key.keysym.sym == SDLK_SPACE) core.state().playing = !core.state().playing;
            if (e.key.keysym.sym == SDLK_HOME) {
              resetView(core.state());
              core.resize(vo.width, vo.height);  // applies the view options
            }
            break;
          case SDL_MOUSEMOTION:
            core.mouseMove(float(e.motion.x), float(e.motion.y));
            break;
          case SDL_MOUSEBUTTONDOWN:
          case SDL_MOUSEBUTTONUP: {
            const int b = e.button.button == SDL_BUTTON_LEFT     ? 0
                          : e.button.button == SDL_BUTTON_RIGHT  ? 1
                          : e.button.button == SDL_BUTTON_MIDDLE ? 2
                                                                 : -1;
            core.mouseMove(float(e.button.x), float(e.button.y));
            if (b >= 0) core.mouseButton(b, e.type == SDL_MOUSEBUTTONDOWN);
            break;
          }
          case SDL_MOUSEWHEEL:
            core.mouseWheel(float(e.wheel.y));
            break;
          case SDL_WINDOWEVENT:
            if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) {
              vo.width = std::max(16, e.window.data1);
              vo.height = std::max(16, e.window.data2);
              core.resize(vo.width, vo.height);
            }
            break;
          default:
            break;
        }
      }
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      window.show(core.frame(dt));
      if (exit_after && core.frameCount() >= *exit_after) running = false;
      // About 60 frames per second at most.
      const double spent =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - now).count();
      if (spent < 1.0 / 60.0) SDL_Delay(Uint32((1.0 / 60.0 - spent) * 1000.0));
    }
    if (const auto shot = args.get("screenshot")) {
      writePng(*shot, core.image());
      std::printf("kinviz: wrote %s (%dx%d)\n", shot->c_str(), core.image().width,
                  core.image().height);
    }
    if (const auto state = args.get("state")) writeText(*state, core.stateDump());
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "kinviz: " << e.what() << "\nusage: " << args.usage() << "\n";
    return 2;
  } catch (const SceneError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "kinviz: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace kinviz
