#pragma once
// The CPU layer of the renderer: a scene and its evaluated state at time t -> a draw list
// (bodies, frame triads, position vectors head to tail, velocity / acceleration / angular
// velocity arrows, traces, ICR markers, centrodes, labels, grid, legend). No GL.

#include <optional>
#include <vector>

#include "kinematics/evaluate.hpp"
#include "kinematics/scene.hpp"
#include "render/draw_list.hpp"

namespace kinviz::render {

enum class Theme { Light, Dark };

/// Which layers a picture shows (each only where the scene asks for it).
struct Layers {
  bool bodies = true;
  bool frames = true;
  bool labels = true;
  bool points = true;
  bool vectors = true;  ///< position vectors
  bool velocity = true;
  bool acceleration = true;
  bool angular_velocity = true;
  bool traces = true;
  bool icr = true;
  bool centrodes = true;
  bool grid = true;
  bool legend = true;
  bool annotations = true;
  bool dynamics = true;  ///< joint torques, gravity forces, centres of mass (dynamics_view.hpp)
};

/// One layer of a picture: its name (for --hide, the viewer's state), the Layers member that
/// switches it, its label in the viewer's panel and what it shows.
struct LayerInfo {
  const char* name;
  bool Layers::*member;
  const char* label;
  const char* description;
};

/// Every layer, in a fixed order: the one table the command line, the viewer's panel and its
/// state dump use.
const std::vector<LayerInfo>& layerTable();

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
};

/// Colours of one theme, per kind of quantity (the legend explains them).
struct Palette {
  Color background, grid, grid_axis, text, halo;
  Color position, velocity, acceleration, angular_velocity, relative_velocity;
  Color trace, icr, fixed_centrode, moving_centrode, point, pin;
  Color axis_x, axis_y, axis_z;
};

/// The palette of a theme.
const Palette& palette(Theme theme);

/// What spans the whole motion, sampled once over the scene's time span: the bounds (for
/// auto-framing), the traces, the centrodes and the places the picture shows at some time
/// (for the legend's corner).
struct MotionSamples {
  std::vector<double> times;                         ///< even sample times (centrodes, bounds)
  std::vector<double> trace_times;                   ///< of traces: even, refined (motion_traces)
  std::vector<std::vector<Eigen::Vector3f>> traces;  ///< per show.traces entry, at trace_times
  std::vector<std::vector<Eigen::Vector3f>> trace_velocities;  ///< exact, as traces
  struct CentrodeTrace {
    std::vector<std::vector<Eigen::Vector3f>> fixed;   ///< pieces in I (breaks at infinity)
    std::vector<std::vector<Eigen::Vector3d>> moving;  ///< pieces in the body's frame
  };
  std::vector<CentrodeTrace> centrodes;      ///< per show.centrodes entry
  Eigen::AlignedBox3d bounds;                ///< of the whole motion
  double characteristic = 1.0;               ///< size of the mechanism (world units)
  std::vector<Eigen::Vector3f> places;       ///< frame origins, points, velocity arrows over time
  std::vector<Eigen::Vector3f> body_places;  ///< along the bodies (link bars, centres) over time
  std::vector<std::pair<double, double>> coordinate_ranges;  ///< per coordinate: min, max of q
  std::vector<Data> instants;  ///< the state at every 8th sample time and the last (framing)
};

/// Samples the motion over the scene's time span (one evaluation per sample). Throws LoopError
/// if a loop cannot close.
MotionSamples sampleMotion(const kinviz::Scene& scene, const ViewOptions& options);

/// Builds draw lists of one scene: a pure function of the scene, the evaluated Data of the
/// instant shown (kinematics/evaluate.hpp), the motion samples, the view options and the
/// camera, as MuJoCo's mjv_updateScene receives mjData. It evaluates nothing; build() is const
/// and safe to call from several threads at once. The caller evaluates each instant once and
/// shares that Data with the HUD and the viewer's readout.
class SceneView {
 public:
  /// Samples the motion (sampleMotion). Throws LoopError if a loop cannot close.
  SceneView(const kinviz::Scene& scene, const ViewOptions& options);
  /// With motion samples taken before (they depend on the scene and options.trace_samples and
  /// the velocity scale only).
  SceneView(const kinviz::Scene& scene, const ViewOptions& options, MotionSamples motion);

  /// The picture of `now` (evaluated at now.time; traces end there and fade). ghosts: earlier
  /// instants drawn as fading translucent bodies (stroboscopic figure); traces then cover the
  /// whole span.
  DrawList build(const Data& now, const std::vector<const Data*>& ghosts = {}) const;
  /// A still figure of `now`: like build(), with the traces over the whole time span and the
  /// legend in the corner that covers the least of this picture (an animation keeps the one
  /// corner chosen for its whole motion).
  DrawList buildFigure(const Data& now, const std::vector<const Data*>& ghosts = {}) const;
  /// The motion samples in use.
  const MotionSamples& motion() const { return motion_; }
  /// Frames the camera on this one picture (a still figure: buildFigure of the same now and
  /// ghosts) instead of on the whole motion; an options.camera is kept. See scene_framing.cpp.
  void frameFor(const Data& now, const std::vector<const Data*>& ghosts = {});

  /// The camera in use (auto-framed unless overridden).
  const Camera& camera() const { return camera_; }
  const ViewOptions& options() const { return options_; }
  /// Changes options that need no new sampling (layers, theme, scales, size, camera orbit).
  void setOptions(const ViewOptions& options);

 private:
  void frameCamera();  // scene_framing.cpp, as frameFor and fitCamera
  void fitCamera(const std::vector<const Data*>& instants, const std::vector<const Data*>& ghosts,
                 bool still);
  void addBodies(DrawList& list, const Data& data, float alpha) const;
  void addFrames(DrawList& list, const Data& data) const;
  void addPointsAndVectors(DrawList& list, const Data& data) const;
  void addArrows(DrawList& list, const Data& data) const;
  void addTraces(DrawList& list, const Data& data, bool whole_span) const;
  void addIcr(DrawList& list, const Data& data) const;
  void addGrid(DrawList& list) const;
  void addLegend(DrawList& list, std::size_t grid_lines, bool still) const;
  DrawList buildImpl(const Data& now, const std::vector<const Data*>& ghosts, bool whole_span,
                     bool still) const;
  void chooseLegendCorner();
  float worldPerPixel() const;

  const kinviz::Scene& scene_;
  ViewOptions options_;
  Camera camera_;
  MotionSamples motion_;
  int legend_corner_ = 0;       ///< chosen once per camera from the motion samples
  bool legend_framed_ = false;  ///< legend_corner_ was kept free by the framing (stills too)
  /// Per show.dynamics.torques entry, the free angle its arc keeps over the whole motion
  /// (steadyTorqueGaps), chosen once per camera like the framing.
  std::vector<int> torque_gaps_;
};

}  // namespace kinviz::render
