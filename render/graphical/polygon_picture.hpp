#pragma once
// The picture of a velocity or acceleration polygon (kinematics/graphical/), for a panel beside
// the mechanism: the pole o (o' for accelerations), one arrow from the pole to each vertex, the
// vertices labelled in lowercase as textbooks write them (a, b, ...; a' for accelerations; the
// link's point under a sliding point with the link's label, a_4), the edges between them (for
// accelerations each edge as its normal and tangential parts, or its Coriolis and sliding
// parts, head to tail), a title and a scale bar with its value. A draw list in the panel's
// pixels (the composition overlay's camera), finished like any other (finishPicture).

#include <string>

#include "kinematics/graphical/acceleration_polygon.hpp"
#include "kinematics/graphical/velocity_polygon.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/view/palette.hpp"

namespace kinviz::render {

struct PolygonPictureStyle {
  int width = 600, height = 400;  ///< the panel, pixels (scale applied)
  float scale = 1.0f;
  Theme theme = Theme::Light;
  bool transparent = false;
};

/// A length a scale bar can show: 1, 2 or 5 times a power of ten, at most `most`.
double niceScaleLength(double most);

/// The velocity polygon's picture, fitted into the panel.
DrawList velocityPolygonPicture(const Scene& scene, const VelocityPolygon& polygon,
                                const PolygonPictureStyle& style);

/// The acceleration polygon's picture, fitted into the panel.
DrawList accelerationPolygonPicture(const Scene& scene, const AccelerationPolygon& polygon,
                                    const PolygonPictureStyle& style);

}  // namespace kinviz::render
