#pragma once
// The viewer's side panel (Dear ImGui, beside the picture; a figure's panels are
// kinematics/scene/figure/panels_spec.hpp): timeline, coordinate overrides, layer toggles, arrow
// scales, camera, a live readout and the export buttons. Only ImGui:: calls: it edits the state
// it is given by reference and says what changed; the viewer turns that into pictures. Runs
// without a window (tests feed ImGui synthetic input).

#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/view/view_options.hpp"

namespace kinviz {

/// A slider override of one coordinate: while enabled, q is held at `value` (q' = q'' = 0).
struct CoordinateOverride {
  bool enabled = false;
  double value = 0.0;
};

/// What the live readout shows: a point or a frame origin, components in a chosen frame.
struct ReadoutChoice {
  bool frame = false;  ///< false: model point `index`; true: origin of frame `index`
  int index = 0;
  int expressed_in = 0;  ///< frame whose axes the components refer to (0 = I)
};

/// Position, velocity and acceleration relative to I of the chosen point, components in F.
struct Readout {
  std::string name;
  Eigen::Vector3d F_r_OP = Eigen::Vector3d::Zero();
  Eigen::Vector3d F_v_P = Eigen::Vector3d::Zero();
  Eigen::Vector3d F_a_P = Eigen::Vector3d::Zero();
};

/// A widget's rectangle in panel pixels (top-left origin), recorded for tests and scripts.
struct WidgetRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  /// Returns the centre x / y.
  float cx() const { return 0.5f * (x0 + x1); }
  float cy() const { return 0.5f * (y0 + y1); }
};

/// The plot panel beside the picture, as chosen in the panel's Plot tab (or by --plot).
struct PlotChoice {
  bool shown = false;            ///< the viewer shows the plot panel
  bool under = false;            ///< under the picture instead of beside it
  std::string quantities;        ///< comma-separated names (the columns of `eval --csv`)
  std::array<char, 512> edit{};  ///< the Plot tab's text field while it is edited
};

/// Everything the panel edits. The viewer owns it; the panel only changes fields.
struct SidePanelState {
  double time = 0.0;
  bool playing = false;
  double speed = 1.0;  ///< playback seconds of scene time per wall-clock second
  bool loop = true;
  std::vector<CoordinateOverride> overrides;      ///< one per coordinate of the model
  std::vector<std::pair<double, double>> ranges;  ///< slider range per coordinate
  render::ViewOptions view;  ///< layers, arrow scales, orbit, zoom, pan, projection
  ReadoutChoice readout;
  PlotChoice plot;
  bool save_figure = false;           ///< request: the viewer saves a figure and clears it
  bool render_sequence = false;       ///< request: the viewer renders the sequence and clears it
  double sequence_progress = -1.0;    ///< 0..1 while a sequence renders, < 0 when idle
  std::vector<std::string> messages;  ///< recent command lines and results, newest last
  std::map<std::string, WidgetRect> widgets;  ///< rectangles of the named widgets, last frame
};

/// What one panel frame changed.
struct SidePanelChanges {
  bool time = false;       ///< time moved (slider, play, step)
  bool overrides = false;  ///< a coordinate override changed: the scene must be rebuilt
  bool view = false;       ///< layers, scales or camera changed
  bool plot = false;       ///< the plot panel was shown, hidden, moved or given new quantities
  /// True when anything changed.
  bool any() const { return time || overrides || view || plot; }
};

/// Width of the panel window in pixels.
inline constexpr float kPanelWidth = 330.0f;

/// Initial state for a scene: time at the start, no overrides, the given view options.
SidePanelState initialSidePanelState(const Scene& scene, const render::ViewOptions& view);

/// Draws the panel (between ImGui::NewFrame and ImGui::Render) at the right edge of a display
/// of the current ImGui size; `data` is the state at state.time (with the overrides). Returns
/// what changed.
SidePanelChanges drawSidePanel(const Scene& scene, const Data& data, SidePanelState& state);

/// Advances playback by `dt` wall-clock seconds when playing: loops over the scene's time span,
/// or stops at its end. Returns true when the time changed.
bool advancePlayback(const Scene& scene, double dt, SidePanelState& state);

/// Orbit (left drag), pan (right / middle drag) and zoom (wheel) from the current ImGui mouse
/// input, when the panel does not want the mouse. Returns true when the camera changed.
bool handleCameraMouse(SidePanelState& state);

/// Records the last ImGui item's rectangle as state.widgets[name] (for tests and scripts).
void recordWidget(SidePanelState& state, const std::string& name);

/// Resets orbit, zoom and pan.
void resetView(SidePanelState& state);

/// The readout of `choice` from evaluated data. Throws std::out_of_range for a bad index.
Readout computeReadout(const Model& model, const Data& data, const ReadoutChoice& choice);

/// The scene with the enabled overrides applied (those coordinates become constants).
Scene applyOverrides(const Scene& scene, const std::vector<CoordinateOverride>& overrides);

}  // namespace kinviz
