#pragma once
// Auto-framing: the camera that shows everything a picture draws inside the image, with a free
// band of margin pixels on every side, and as large as that allows. What is drawn has a world
// place and a size in pixels (a label's text box, an arrow's head, a line's width), so each
// thing is given as a FramingItem: a world point and the pixel box it covers around its
// projection. The solve is closed-form per constraint (perspective, or a fixed target) or one
// bisection of a convex function (orthographic with a free target); no trial rendering.
//
// Orthographic: the image shows x = W/2 + s (u - t_u) + dx, y = H/2 - s (v - t_v) + dy for a
// point at (u, v) in the view plane, s = H / (2 half_height) pixels per world unit. Everything
// fits when, along each image axis, max(s u_i + dx1_i) - min(s u_i + dx0_i) <= W - 2 margin (a
// convex, piecewise linear function of s); the largest such s is found by bisection and the
// target centres the content. Perspective: for a fixed target each item's constraint bounds
// the eye's distance from below in closed form; the target is then moved to centre the content
// and the distance solved again, a bounded few times. No GL.

#include <optional>
#include <vector>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// One thing a picture draws: a world point and the box it covers around the point's
/// projection, in output pixels (x right, y down; px.x0 <= px.x1, px.y0 <= px.y1, the box need
/// not contain the point: a label's offset).
struct FramingItem {
  Eigen::Vector3f world{0, 0, 0};
  Box2 px{};
};

/// How to look and what to fit.
struct FramingView {
  Projection projection = Projection::Orthographic;
  Eigen::Vector3f towards_eye{0, 0, 1};  ///< unit direction from the target to the eye
  Eigen::Vector3f up{0, 1, 0};
  float fovy_deg = 35.0f;
  int width = 1280, height = 720;
  float margin_px = 0.0f;  ///< free band on every side of the image
  /// Room kept free beyond the margin on each side (the legend's strip), pixels.
  float reserve_left = 0.0f, reserve_top = 0.0f, reserve_right = 0.0f, reserve_bottom = 0.0f;
  std::optional<Eigen::Vector3f> target;  ///< a fixed target (else chosen to centre the content)
  /// Smallest orthographic half height (perspective: the same at the target's distance), so a
  /// picture of one point does not zoom without end.
  float min_half_height = 0.2f;
};

/// The camera that shows every item inside the image with the margin, as large as possible:
/// orthographic half_height, target and eye, or perspective eye distance and target. When the
/// pixel boxes alone do not fit, the world extent gets half the image. Near and far planes
/// enclose every item. Items that are not finite are left out; no items: a camera on the
/// origin of half height min_half_height.
Camera frameItems(const std::vector<FramingItem>& items, const FramingView& view);

}  // namespace kinviz::render
