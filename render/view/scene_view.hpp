#pragma once
// The CPU layer of the renderer: a scene and its evaluated state at time t -> a draw list
// (bodies, frame triads, position vectors head to tail, velocity / acceleration / angular
// velocity arrows, traces, ICR markers, centrodes, labels, grid, legend). No GL.
//
// SceneView orchestrates; each kind of item has its own file:
//   view_options.hpp, layers.hpp, palette.hpp  what a picture shows and in which colours
//   motion_samples.hpp                          the whole motion, sampled once (sampleMotion)
//   body_view.cpp, frame_view.cpp               bodies; frame triads
//   point_vector_view.cpp, arrow_view.cpp       points and position vectors; velocity,
//                                               acceleration and angular velocity arrows
//   trace_view.cpp, icr_view.cpp                traces; ICRs, instant centres and centrodes
//   kennedy_view.cpp                            Kennedy's construction (graphical.instant_centres)
//   curvature_view.cpp                          a link's curvature (graphical.curvature)
//   grid_view.cpp, legend_view.cpp              the ground grid; the legend and its corner
//   view_parts.hpp                              what these share (sizes, labels, names)

#include <vector>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/view/layers.hpp"
#include "render/view/motion_samples.hpp"
#include "render/view/palette.hpp"
#include "render/view/view_options.hpp"

namespace kinviz::render {

/// Builds draw lists of one scene: a pure function of the scene, the evaluated Data of the
/// instant shown (kinematics/multibody/evaluate.hpp), the motion samples, the view options and the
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
  void addBodies(DrawList& list, const Data& data, float alpha) const;      // body_view.cpp
  void addFrames(DrawList& list, const Data& data) const;                   // frame_view.cpp
  void addPointsAndVectors(DrawList& list, const Data& data) const;         // point_vector_view.cpp
  void addArrows(DrawList& list, const Data& data) const;                   // arrow_view.cpp
  void addTraces(DrawList& list, const Data& data, bool whole_span) const;  // trace_view.cpp
  void addIcr(DrawList& list, const Data& data) const;                      // icr_view.cpp
  void addKennedy(DrawList& list, const Data& data) const;                  // kennedy_view.cpp
  void addCurvature(DrawList& list, const Data& data) const;                // curvature_view.cpp
  void addGrid(DrawList& list) const;                                       // grid_view.cpp
  void addLegend(DrawList& list, std::size_t grid_lines, bool still) const;  // legend_view.cpp
  DrawList buildImpl(const Data& now, const std::vector<const Data*>& ghosts, bool whole_span,
                     bool still) const;
  void chooseLegendCorner();  // legend_view.cpp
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
