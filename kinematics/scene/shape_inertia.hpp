#pragma once
// The inertia of a body's solid shape (scene.hpp's BodySpec) of uniform density, in the
// coordinates of the frame the body is attached to (the shape placed by its rotation and
// position). Shapes as drawn: box (full extents), cylinder and capsule (radius, length along the
// shape's z, centred; a capsule's hemispherical caps lie beyond the length), sphere, cone (base
// radius at z = 0, apex at z = length), link (counted as a solid cylinder of diameter `width`
// from `from` to `to`), mesh (the solid its closed surface encloses; an open surface counts as its
// bounding box).

#include "kinematics/scene/scene.hpp"
#include "kinematics/spatial/spatial_inertia.hpp"

namespace kinviz {

/// The shape's volume (m^3).
double shapeVolume(const BodySpec& body);

/// The inertia of the shape with the given total mass (>= 0), in its frame's coordinates.
SpatialInertia shapeInertia(const BodySpec& body, double mass);

}  // namespace kinviz
