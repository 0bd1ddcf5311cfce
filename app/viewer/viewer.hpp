#pragma once
// `kinviz view SCENE`: the interactive viewer. ViewerCore is the windowless part (scene, panel
// state, offscreen rendering of the scene with the ImGui panel drawn into the same frame,
// exports); runView() adds the SDL2 window, which only blits the finished RGBA frames, so what
// the window shows is what the PNGs and figures contain.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/plot/plot_panel_request.hpp"
#include "app/plot/plot_scrub.hpp"
#include "app/viewer/side_panel.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/backends/gl/gl_renderer.hpp"
#include "render/draw_list/image.hpp"
#include "render/finish/picture.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz {

/// How to start the viewer.
struct ViewerOptions {
  std::string scene;              ///< built-in example name or YAML path, as on the command line
  std::vector<std::string> sets;  ///< the command line's --set NAME=VALUE
  int width = 1100;               ///< frame (window) size in pixels
  int height = 680;
  render::ViewOptions view;  ///< theme, projection, layers, scales, camera (size is ignored)
  render::RendererOptions renderer;
  std::string out_dir;               ///< folder of saved figures and sequences; empty: out/NAME
  std::optional<double> start_time;  ///< initial time (default: the scene's start)
  bool playing = false;              ///< start playing
  double sequence_duration = 0;      ///< seconds of "Render sequence"; 0: the scene's span
  std::vector<std::string> plot;     ///< --plot: quantities of a plot panel beside the picture
  bool plot_under = false;           ///< --plot-under: the plot panel under the picture
};

/// One input event in window pixels; ImGui sees them in order, at most one press or release of
/// each button per frame (so a click shorter than a frame is not lost).
struct InputEvent {
  enum class Kind { Move, Button, Wheel, Key, Text } kind = Kind::Move;
  float x = 0, y = 0;  ///< Move: pointer position
  int button = 0;      ///< Button: 0 left, 1 right, 2 middle; Key: an ImGuiKey_ value
  bool down = false;   ///< Button, Key: pressed or released
  float wheel = 0;     ///< Wheel: vertical steps, positive away from the user
  std::string text{};  ///< Text: typed characters (UTF-8)
};

/// The viewer without a window. Throws SceneError / UsageError / LoopError / GlError from the
/// constructor like the render command does.
class ViewerCore {
 public:
  explicit ViewerCore(ViewerOptions options);
  ~ViewerCore();
  ViewerCore(const ViewerCore&) = delete;
  ViewerCore& operator=(const ViewerCore&) = delete;

  /// Queues an input event for the next frames.
  void queue(const InputEvent& event);
  /// Shorthands for queue().
  void mouseMove(float x, float y);
  void mouseButton(int button, bool down);
  void mouseWheel(float steps);
  /// A key (an ImGuiKey_ value: Enter, Backspace, arrows, ...) pressed or released, and typed
  /// text, for the panel's text fields.
  void key(int imgui_key, bool down);
  void textInput(const std::string& utf8);
  /// True while a text field of the panel has the keyboard (the window's shortcuts then type).
  bool wantsTextInput() const;

  /// Runs one frame after `dt` wall-clock seconds: input, panel, playback, camera, export
  /// requests, then renders the scene with the panel into image(). Returns image().
  const render::Image& frame(double dt);
  /// Changes the frame size (the window was resized); sizes outside 16..8192 throw UsageError.
  void resize(int width, int height);

  /// The panel state (tests and the window's key shortcuts change it directly).
  SidePanelState& state() { return state_; }
  const SidePanelState& state() const { return state_; }
  /// The scene as shown (with the held coordinates).
  const Scene& scene() const { return scene_; }
  /// The state at state().time of scene().
  const Data& data() const { return data_; }
  /// The last frame.
  const render::Image& image() const { return image_; }
  /// Frames rendered so far.
  long frameCount() const { return frames_; }
  /// View options of exports: the panel's, at the frame size, without the panel offset.
  render::ViewOptions exportView() const;
  /// The plot panel on screen (laid out left of the control panel), or null when hidden.
  const PlotPanel* plot() const { return plot_ ? &*plot_ : nullptr; }
  /// Times the plot's series were sampled (once per scene load and choice of quantities).
  long plotSamplings() const { return plot_samplings_; }

  /// `kinviz figure ...` words (without "kinviz") reproducing the current picture into `png`.
  std::vector<std::string> figureCommand(const std::string& png) const;
  /// `kinviz render ...` words (without "kinviz") reproducing the sequence into `dir`.
  std::vector<std::string> renderCommand(const std::string& dir) const;
  /// Saves the current figure (through the figure command itself); returns its command line.
  std::string saveFigure();
  /// True while a "Render sequence" runs (it advances a few frames per frame()).
  bool sequenceRunning() const;

  /// key=value lines: time, playing, speed, loop, layers, scales, camera, held coordinates,
  /// frame count and the rectangles of the panel's named widgets ("widget.NAME=x0,y0,x1,y1").
  std::string stateDump() const;

 private:
  struct Sequence;
  void rebuildScene();
  /// Lays the plot panel out for the frame (resampling when the scene or the quantities
  /// changed); hides it with a message when it cannot be shown, or throws when `strict`.
  void rebuildPlot(bool strict = false);
  PlotPanelRequest plotRequest(bool on_screen) const;
  /// View options of the mechanism's picture on screen: its part of the frame.
  render::ViewOptions screenView() const;
  void applyInput();
  void runRequests();
  void stepSequence();
  void message(const std::string& line);

  ViewerOptions options_;
  Scene base_;   ///< as loaded
  Scene scene_;  ///< base_ with the held coordinates
  SidePanelState state_;
  Data data_;
  std::unique_ptr<render::SceneView> view_;
  render::LabelHistory label_history_;       ///< label placement carried from frame to frame
  std::optional<render::DrawList> picture_;  ///< the last finished picture of the scene
  std::unique_ptr<render::GlRenderer> renderer_;
  struct Gui;
  std::unique_ptr<Gui> gui_;
  std::vector<InputEvent> pending_;
  bool mouse_down_[3] = {false, false, false};
  std::vector<bool> keys_down_;  ///< per ImGuiKey_ value
  render::Image image_;
  long frames_ = 0;
  std::unique_ptr<Sequence> sequence_;
  std::optional<render::PlotModel> plot_model_;  ///< the series of scene_, sampled once
  std::string plot_model_of_;                    ///< the quantities plot_model_ holds
  std::optional<PlotPanel> plot_;                ///< laid out for the frame size
  PlotScrub scrub_;
  long plot_samplings_ = 0;
};

/// `kinviz view SCENE [options]`; returns the exit status (0 ok, 1 failure, 2 bad input).
int runView(const std::vector<std::string>& words);

}  // namespace kinviz
