#pragma once
// The shaded solids of a draw list as flat polygons in pixels, sorted back to front (painter's
// algorithm), for backends that draw vectors instead of rasterising with a depth buffer.
//
// The solids are tessellated from the same unit meshes and levels of detail as the GL picture
// (unit_meshes.hpp; parts and level of detail from screen_geometry.hpp), back faces are dropped,
// and each face gets the colour the GL mesh shader gives its middle: ambient plus diffuse light,
// darkened towards the silhouette for outlined solids. The dark outline the GL picture draws with
// grown back-face hulls becomes the back faces of the same grown hull here, ordered with the rest,
// so the solid in front covers all but a rim of it. The order is exact, also where solids cross
// (polygon_depth_order.hpp). No GL.

#include <memory>
#include <vector>

#include "render/draw_list/draw_list.hpp"
#include "render/solids/sphere_gradient.hpp"

namespace kinviz::render {

/// One face to fill: a convex polygon in pixels (x right, y down), straight-alpha colour (after
/// mergeSolidFacets, solid_facet_merge.hpp, a simple polygon, not always convex). A round
/// solid's face is lit as the GL shader lights its corners, interpolated: a linear gradient from
/// `from` (from_color) to `to` (to_color), or through `stops` when there are any; `color` is
/// then its mean.
struct ShadedPolygon {
  std::vector<Eigen::Vector2f> points;
  Color color;
  /// Per edge (points[i] -> points[i + 1]): shared with a neighbouring face of the same
  /// surface (a backend may grow the polygon there to close anti-aliasing seams) or on the
  /// outline (left exactly where it is).
  std::vector<char> inner_edge;
  bool gradient = false;
  Eigen::Vector2f from{0, 0}, to{0, 0};
  Color from_color, to_color;
  std::vector<GradientStop> stops{};  ///< when not empty: the gradient's colours, in order
  float depth = 0;                    ///< distance from the eye along the view direction (sort key)
  bool hull = false;                  ///< a face of an outline hull (flat dark colour)
  bool opaque = true;                 ///< the solid is opaque (alpha 1)
  std::size_t mesh = 0;               ///< index of the solid in DrawList::meshes
  /// A face of a sphere part (a sphere, a capsule's end) when asked for (SphereFill::Radial):
  /// the one gradient of the whole part, shared by its faces; a backend fills with it instead
  /// of the face's own colours, and mergeSolidFacets joins the part's faces under it.
  std::shared_ptr<const RadialGradient> radial{};
};

/// How the faces of sphere parts are coloured: each by its own (linear) shading, or also
/// with the one radial gradient of its part (ShadedPolygon::radial; orthographic cameras).
enum class SphereFill { Facets, Radial };

/// The visible faces of every drawable solid of `list` (the image is list.width x
/// list.height) in drawing order, back to front (faces that cross are split).
std::vector<ShadedPolygon> shadedSolids(const DrawList& list,
                                        SphereFill spheres = SphereFill::Facets);

/// The same, for only the faces whose pixel box meets one of `regions`: what is seen inside
/// them (a face outside every region covers none of them), for a caller that looks at parts of
/// the picture (the labels' surroundings) without ordering every face of the image.
std::vector<ShadedPolygon> shadedSolids(const DrawList& list, const std::vector<Box2>& regions);

/// The factor the GL mesh shader multiplies a solid's colour by at a surface point with unit
/// normal `normal` (world) at `world`; `edge_darkening` for outlined solids.
float shadeFactor(const DrawList& list, const Eigen::Vector3f& normal, const Eigen::Vector3f& world,
                  bool edge_darkening);

/// The colour the GL mesh shader gives a surface point with unit normal `normal` (world) at
/// `world`, for a solid of colour `color`; `edge_darkening` for outlined solids.
Color shadeSurface(const DrawList& list, const Color& color, const Eigen::Vector3f& normal,
                   const Eigen::Vector3f& world, bool edge_darkening);

}  // namespace kinviz::render
