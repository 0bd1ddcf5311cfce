#pragma once
// Screen geometry: the draw list's items projected to output pixels (x right, y down, origin
// top-left), with every _px size multiplied by the draw list's scale. The one place that
// decides how big an arrow head is, where a dash starts or how a marker is made, so the raster
// and the vector backends draw the same shapes. No GL.

#include <vector>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// World -> pixels for one draw list (its camera, size and scale).
class Projector {
 public:
  explicit Projector(const DrawList& list);
  Projector(const Camera& camera, int width, int height, float scale);
  /// Pixel position and NDC depth of a world point (valid: in front of the eye and finite).
  ScreenPoint project(const Eigen::Vector3f& world) const;
  /// The camera's world -> clip matrix (OpenGL convention, y up).
  const Eigen::Matrix4f& viewProjection() const { return view_proj_; }
  int width() const { return width_; }
  int height() const { return height_; }
  float scale() const { return scale_; }
  const Camera& camera() const { return camera_; }

 private:
  Camera camera_;
  Eigen::Matrix4f view_proj_;
  int width_, height_;
  float scale_;
};

/// The colour `c` darkened by factor f (alpha kept): outlines of arrows, markers and solids.
Color darker(const Color& c, float f);

/// An arrow on screen (see ScreenArrow): the head is head_px long but at most 0.7 of the
/// arrow's screen length (per head), the shaft width_px wide; outline 1 px, 0.35 as dark.
ScreenArrow screenArrow(const Arrow& arrow, const Projector& p);

/// A polyline on screen (see ScreenPolyline); repeated pixel points are dropped.
ScreenPolyline screenPolyline(const Polyline& line, const Projector& p);

/// The pieces of `line` to stroke: for a dashed line each dash as its own open path (with
/// its along values), for a solid line the runs themselves.
std::vector<ScreenPolyline::Run> dashes(const ScreenPolyline& line);

/// A marker on screen (see ScreenMarker).
ScreenMarker screenMarker(const Marker& marker, const Projector& p);

/// The footprint of a solid on screen (see ScreenSolid).
ScreenSolid screenSolid(const Mesh& mesh, const Projector& p);

/// The level of detail (index into kRoundSegments, unit_meshes.hpp) of a solid's round parts:
/// from its radius in pixels where it is nearest to the eye.
int solidDetail(const Mesh& mesh, const Projector& p);

/// One unit mesh (unit_meshes.hpp) placed by a model matrix; a solid is one to three of them.
struct SolidPart {
  enum Unit { Box, Cylinder, Sphere, Cone } unit = Box;
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
};

/// The unit-mesh parts of a solid, grown by `grow` world units (the outline hull).
std::vector<SolidPart> solidParts(const Mesh& mesh, float grow = 0.0f);

/// The distance in pixels from point q to the segment ab.
float distanceToSegment(const Eigen::Vector2f& q, const Eigen::Vector2f& a,
                        const Eigen::Vector2f& b);

/// The distance in pixels from box to the item `ref` of the finished picture (0 when they
/// touch; infinity for ItemKind::None or an item not on screen), and the nearest point of the
/// item to the box in *nearest.
float distanceToItem(const Box2& box, const FinishedPicture& picture, ItemRef ref,
                     Eigen::Vector2f* nearest = nullptr);

}  // namespace kinviz::render
