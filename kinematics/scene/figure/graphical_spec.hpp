#pragma once
// The graphical constructions a scene asks for (the `graphical:` key, scene_graphical.hpp): the
// velocity and acceleration polygons of some links' points, and Kennedy's construction of the
// instant centres of some links. Names resolved, every point checked to lie on its link.

#include <vector>

#include "kinematics/graphical/polygon_request.hpp"

namespace kinviz {

struct GraphicalSpec {
  PolygonRequest polygons;           ///< no links and no sliding points: no polygons
  std::vector<int> instant_centres;  ///< Kennedy's construction of these links (frames), or none
  bool hasPolygons() const { return !polygons.links.empty() || !polygons.sliding.empty(); }
};

}  // namespace kinviz
