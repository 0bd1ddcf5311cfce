#pragma once
// The draw list: everything one picture shows, in plain data. The CPU layer (scene state ->
// draw list) fills it; the GL layer (gl_renderer.hpp) only knows how to draw it. No GL here.
//
// Units: positions in world units (the scene's metres), sizes marked _px in pixels at
// scale 1; the GL layer multiplies every _px size by DrawList::scale (print figures).

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace kinviz::render {

/// Linear-light-agnostic RGBA colour, components in [0, 1].
struct Color {
  float r = 0, g = 0, b = 0, a = 1;
};

// ---------------------------------------------------------------------------------------------
// Camera
// ---------------------------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------------------------
// Items
// ---------------------------------------------------------------------------------------------

enum class Shape { Box, Cylinder, Sphere, Capsule, Cone };

/// A shaded solid: the unit shape scaled by size and placed by pose (world <- shape).
/// Box: size = full extents. Cylinder, Capsule: radius size.x, length size.z along local z,
/// centred on the origin (a capsule's caps are added beyond the length). Sphere: radius size.x.
/// Cone: base radius size.x at z = 0, apex at z = size.z. Alpha < 1 draws it translucent
/// (stroboscopic ghosts) after all opaque items.
struct Mesh {
  Shape shape = Shape::Box;
  Eigen::Vector3f size{1, 1, 1};
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  Color color;
  bool outline = true;  ///< dark silhouette / edge lines so planar figures stay crisp
};

/// What a vector quantity is; the legend and the colour scheme are per kind.
enum class Quantity {
  Position,
  Velocity,
  Acceleration,
  AngularVelocity,
  AngularAcceleration,
  FrameAxis,
  Other
};

/// An arrow from tail to head (world), with a proper cone-shaped head; width and head length
/// in pixels. double_head draws the two-headed arrow used for angular quantities.
struct Arrow {
  Eigen::Vector3f tail{0, 0, 0};
  Eigen::Vector3f head{1, 0, 0};
  Color color;
  Quantity quantity = Quantity::Other;
  float width_px = 3.0f;
  float head_px = 14.0f;
  bool double_head = false;
};

/// A thick anti-aliased polyline. fade: alpha ramps from 0 at points.front() to color.a at
/// points.back() (trajectories). dashed: dashes dash_px long.
struct Polyline {
  std::vector<Eigen::Vector3f> points;
  Color color;
  float width_px = 2.0f;
  bool fade = false;
  bool dashed = false;
  float dash_px = 8.0f;
  bool on_top = false;  ///< drawn without depth test (grid stays under, traces over)
};

enum class MarkerShape { Dot, Circle, Cross, Icr };

/// A screen-facing marker of fixed pixel size at a world point. Icr: ring with a cross.
struct Marker {
  Eigen::Vector3f position{0, 0, 0};
  Color color;
  MarkerShape shape = MarkerShape::Dot;
  float size_px = 8.0f;
};

enum class Script { Normal, Subscript, Superscript };

/// One run of text with one style. Text is UTF-8; a combining dot above (U+0307) or two dots
/// (U+0308) after a letter are drawn over it (phi-dot).
struct TextSpan {
  std::string text;
  Script script = Script::Normal;
  bool bold = false;
  bool italic = false;
};

enum class Align { Left, Center, Right };

/// A label: spans laid out left to right, anchored at a world point (or a pixel position when
/// screen_space), moved by offset_px (x right, y down), with an optional halo. The GL layer
/// keeps it inside the image.
struct Text {
  std::vector<TextSpan> spans;
  Eigen::Vector3f anchor{0, 0, 0};
  Eigen::Vector2f offset_px{0, 0};
  bool screen_space = false;  ///< anchor.x, anchor.y are pixels from the top-left
  float size_px = 18.0f;
  Color color;
  Color halo_color{1, 1, 1, 0.85f};
  bool halo = true;
  Align align = Align::Left;
};

/// Directional light (towards the light, world) and an ambient term.
struct Light {
  Eigen::Vector3f direction{0.35f, 0.45f, 1.0f};
  float ambient = 0.35f;
};

/// Everything one image shows.
struct DrawList {
  int width = 1280;
  int height = 720;
  float scale = 1.0f;  ///< multiplies every _px size (print figures)
  Camera camera;
  Light light;
  Color background{1, 1, 1, 1};
  bool transparent = false;  ///< background alpha 0
  std::vector<Mesh> meshes;
  std::vector<Polyline> polylines;
  std::vector<Arrow> arrows;
  std::vector<Marker> markers;
  std::vector<Text> texts;
};

}  // namespace kinviz::render
