#pragma once
// The options of a picture that do not come from the scene: size, print scale, theme, layers,
// arrow scales and the camera's overrides and orbit.

#include <Eigen/Core>
#include <optional>

#include "render/draw_list/camera.hpp"
#include "render/view/layers.hpp"
#include "render/view/palette.hpp"

namespace kinviz::render {

/// Picture options that do not come from the scene.
struct ViewOptions {
  int width = 1280;
  int height = 720;
  float scale = 1.0f;  ///< print scale: multiplies line widths and text sizes
  Theme theme = Theme::Light;
  bool transparent = false;
  Layers layers;
  /// Multiplies the scene's arrow scales (world units per unit of the quantity).
  double velocity_scale = 1.0;
  double acceleration_scale = 1.0;
  double angular_velocity_scale = 1.0;
  std::optional<Projection> projection;  ///< overrides the scene's / the default
  std::optional<Camera> camera;          ///< overrides auto-framing entirely
  /// Camera orbit adjustments (the viewer): added to the scene's azimuth / elevation (deg),
  /// zoom divides the framed size, pan moves the target in view-plane units of the framed size.
  double orbit_azimuth_deg = 0.0;
  double orbit_elevation_deg = 0.0;
  double zoom = 1.0;
  Eigen::Vector2d pan = Eigen::Vector2d::Zero();
  int trace_samples = 400;  ///< samples of each trace over the whole time span
  /// Kennedy's construction (graphical.instant_centres) revealed up to this step: the primary
  /// centres and the secondary ones found in steps 1..kennedy_steps, with the Kennedy lines of
  /// the last step only; all, with every step's lines, when negative.
  int kennedy_steps = -1;
};

}  // namespace kinviz::render
