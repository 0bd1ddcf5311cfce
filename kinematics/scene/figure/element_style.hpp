#pragma once
// The drawing style of single elements of a scene (the scene file's `styles:` mapping,
// docs/scene-format.md "Styles"): colour, line width, dash pattern and opacity of frames,
// points, position vectors, traces and bodies, one-colour frame triads, the ghost style (faded,
// dashed) of frames and bodies, and how stroboscope ghosts are drawn. Plain data, resolved to
// indices by the builder (scene_styles.hpp); the scene view applies it
// (render/view/element_style.hpp).

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace kinviz {

/// What one element's style changes; unset fields keep the scene view's defaults.
struct ElementStyle {
  std::optional<std::array<float, 4>> color;  ///< RGBA in 0..1
  std::optional<float> width_px;              ///< line width (arrows: shaft width), pixels
  std::optional<std::vector<float>> dash_px;  ///< on, off, on, ... pixels; empty: solid
  std::optional<float> opacity;               ///< multiplies the colour's alpha, in [0, 1]
  bool single_colour_triad = false;           ///< frames: all three axes in the frame's colour
  bool ghost = false;                         ///< frames and bodies: drawn in the ghost style
  /// traces: only the last tail_s seconds of the path up to the time drawn, fading out towards
  /// its start (in animations and still figures alike); unset: the whole path
  std::optional<float> tail_s;
};

/// The ghost style: how ghost frames and bodies and the stroboscope's earlier instants look.
struct GhostStyle {
  float opacity = 0.35f;                      ///< ghost frames and bodies (strobe: the latest)
  std::vector<float> dash_px{6.0f, 4.0f};     ///< ghost frames' axes
  std::optional<std::array<float, 4>> color;  ///< one colour for ghost frames (default grey)
  bool time_labels = false;                   ///< strobe ghosts carry "t = 0.50 s"
  /// Not -1: strobe instants carry this coordinate's value instead ("θ₂ = 15°", "s = 0.25 m").
  int label_coordinate = -1;
  std::string label_markup;       ///< its symbol in label markup ("theta_{2}")
  bool label_in_degrees = false;  ///< a revolute coordinate's angle, in degrees (else metres)
};

/// The styles of a scene, by index into the model's frames / points / vectors and the scene's
/// bodies; traces by point index.
struct SceneStyles {
  std::map<int, ElementStyle> frames, points, vectors, traces, bodies;
  GhostStyle ghost;
};

}  // namespace kinviz
