#pragma once
// The camera a picture is seen through: a look-at camera with an orthographic or perspective
// projection, and the projection of world points to output pixels.

#include <Eigen/Geometry>

namespace kinviz::render {

enum class Projection { Orthographic, Perspective };

/// Look-at camera. Orthographic: half_height is half the visible height in world units.
/// Perspective: fovy_deg is the vertical field of view.
struct Camera {
  Projection projection = Projection::Orthographic;
  Eigen::Vector3f eye{0, 0, 10};
  Eigen::Vector3f target{0, 0, 0};
  Eigen::Vector3f up{0, 1, 0};
  float fovy_deg = 35.0f;
  float half_height = 2.0f;
  float near_plane = 0.01f;
  float far_plane = 100.0f;

  /// View matrix (world -> eye), right-handed, looking down -z in eye space.
  Eigen::Matrix4f view() const;
  /// OpenGL clip matrix for the given width / height aspect ratio.
  Eigen::Matrix4f projectionMatrix(float aspect) const;
  /// Pixel position (x right, y down, origin top-left) and depth in [0, 1] of a world point.
  Eigen::Vector3f project(const Eigen::Vector3f& world, int width, int height) const;
  /// World units per pixel at a world point (for sizes given in pixels).
  float worldPerPixel(const Eigen::Vector3f& world, int height) const;
};

}  // namespace kinviz::render
