#pragma once
// The graphical constructions a scene asks for (the `graphical:` key, scene_graphical.hpp): the
// velocity and acceleration polygons of some links' points, Kennedy's construction of the
// instant centres of some links, and the curvature of one link's motion (acceleration pole,
// inflection and second Bresse circles, centres of curvature of some of its points' paths).
// Names resolved, every point checked to lie on its link.

#include <vector>

#include "kinematics/graphical/polygon_request.hpp"

namespace kinviz {

struct GraphicalSpec {
  PolygonRequest polygons;            ///< no links and no sliding points: no polygons
  std::vector<int> instant_centres;   ///< Kennedy's construction of these links (frames), or none
  int curvature_body = -1;            ///< the moving link (frame) of the curvature, or -1: none
  std::vector<int> curvature_points;  ///< points on it whose paths' centres of curvature are drawn
  bool hasPolygons() const { return !polygons.links.empty() || !polygons.sliding.empty(); }
  bool hasCurvature() const { return curvature_body >= 0; }
};

}  // namespace kinviz
