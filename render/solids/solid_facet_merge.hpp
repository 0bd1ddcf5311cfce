#pragma once
// The facets of the shaded solids (solid_polygons.hpp) joined into as few polygons as keep their
// look, for the vector backend: an SVG or PDF of one polygon per mesh facet is megabytes for a
// few links, and slow to open.
//
// Facets of one solid that are drawn one after the other (a run of shadedSolids' order: the
// faces of a convex solid towards the eye, or the back faces of its outline hull, never overlap
// on screen, so they may be drawn in any order among themselves) are joined with neighbours
// they share an edge with, while
//   - the union is one simple polygon (one boundary loop, no hole, no corner touching itself,
//     its area the sum of theirs), and
//   - one linear gradient with stops along one direction (or one flat colour) gives every facet
//     its own colours within the tolerance, at its corners and where the stops cross its edges:
//     a facet's own colours are linear and the gradient is linear between stops, so that bounds
//     the difference everywhere inside.
// So the flat faces of a box stay one each, the back faces of an outline hull become its
// silhouette, the side of a cylinder or a capsule (its shade varies across, not along it)
// becomes one polygon with one multi-stop gradient across it, and a sphere's facets become a
// few dozen patches, or, when they carry their part's radial gradient (ShadedPolygon::radial,
// sphere_gradient.hpp), one polygon under it: a sphere or a capsule's end is one path with one
// gradient wherever nothing is drawn between its pieces.
//
// A facet is gathered with the earlier facets of its solid (and of its sphere part) when it
// overlaps nothing drawn since: by pixel boxes first, then by the convex polygons themselves,
// so that a piece cut off by the depth order next to another solid's piece that only touches
// it joins its own part again. No GL.

#include <vector>

#include "render/solids/solid_polygons.hpp"

namespace kinviz::render {

/// How far (per colour channel, 0..1) a joined polygon's colour may be from the colour of the
/// facets it replaces: three 8-bit levels. The facets' own linear shading is as far from the GL
/// shader's on a sphere, and a 4x zoom of a capsule's end shows no difference.
inline constexpr float kFacetMergeTolerance = 3.0f / 255.0f;

/// `facets` (shadedSolids' output: each a convex polygon, flat or with a two-colour gradient, in
/// drawing order) with each run of consecutive facets of one solid (the same mesh, and all of
/// its outline hull or all not) replaced by fewer polygons covering the same pixels within
/// `tolerance` of the same colours, in the run's place. A joined polygon's inner edges are the
/// inner edges of the facets it is made of, its depth the nearest of theirs (a line that goes
/// under one of them goes under it).
std::vector<ShadedPolygon> mergeSolidFacets(const std::vector<ShadedPolygon>& facets,
                                            float tolerance = kFacetMergeTolerance);

}  // namespace kinviz::render
