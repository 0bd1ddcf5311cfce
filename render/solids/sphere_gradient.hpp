#pragma once
// A sphere on screen shaded by one radial gradient, for the vector backend: the sphere parts of
// the solids (spheres, a capsule's ends) are one path each (their visible facets joined,
// solid_facet_merge.hpp) filled by one gradient, not a few dozen linear-gradient patches, so a
// figure of a few links is tens of kilobytes instead of a megabyte.
//
// Under an orthographic camera a sphere's light (Lambert plus ambient, and the edge darkening of
// outlined solids, as the GL mesh shader gives it: solid_polygons.hpp, shadeFactor) is a
// function of the pixel's place in its disc. Its lines of equal light are not circles, so no
// radial gradient gives it exactly; the gradient here is the focal one (a focal point and an
// end circle, scaled along the light's direction on screen: what SVG 1.1, PDF and cairo all
// draw alike) whose colour is nearest to it at the pixels that are drawn (the part's visible
// facets), found by Nelder-Mead over the focal point, the circle and the scale, the colours
// along it then read off the light itself. No GL.

#include <vector>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// One colour of a multi-stop gradient: at `offset` (0 at the gradient's start, 1 at its end).
struct GradientStop {
  float offset = 0;
  Color color;
};

/// A radial gradient as SVG, PDF and cairo draw it (pad beyond its ends). In pattern
/// coordinates q it runs from the focal point `focus` (t = 0) to the circle of radius `radius`
/// about `centre` (t = 1): the colour at q is the stops' colour at the t for which q lies on the
/// circle of centre focus + t (centre - focus) and radius t radius. Pixels are
/// linear * q + offset. The focus is inside the circle.
struct RadialGradient {
  Eigen::Vector2f focus{0, 0}, centre{0, 0};
  float radius = 1;
  Eigen::Matrix2f linear = Eigen::Matrix2f::Identity();
  Eigen::Vector2f offset{0, 0};
  std::vector<GradientStop> stops{};

  /// t at pixel px (in [0, 1]).
  float parameter(const Eigen::Vector2f& px) const;
  /// The colour at pixel px.
  Color colourAt(const Eigen::Vector2f& px) const;
};

/// A sphere on screen under an orthographic camera: its disc (pixels), the light towards the
/// light in view coordinates (x right, y up, z towards the eye; unit), the ambient term, the
/// solid's colour and whether it is outlined (edge darkening).
struct ScreenSphere {
  Eigen::Vector2f centre{0, 0};
  float radius = 1;
  Eigen::Vector3f light{0, 0, 1};
  float ambient = 0.35f;
  Color color;
  bool edge_darkening = true;
};

/// The GL shader's factor on the colour at pixel px of the sphere (Lambert, ambient and edge
/// darkening, at the normal of the sphere at that pixel; outside the disc, at its rim).
float sphereShade(const ScreenSphere& sphere, const Eigen::Vector2f& px);

/// The gradient nearest to the sphere's shading at `samples` (pixels of the part that is drawn;
/// at least one), its colours the solid's colour times the shade (alpha the colour's). The
/// largest difference from sphereShade times the colour at the samples, per channel in 0..1,
/// in *max_error when given. `near`: the gradient of another sphere under the same light
/// (one orthographic picture): the search starts from its shape and is shorter.
RadialGradient sphereGradient(const ScreenSphere& sphere,
                              const std::vector<Eigen::Vector2f>& samples,
                              float* max_error = nullptr, const RadialGradient* near = nullptr);

}  // namespace kinviz::render
