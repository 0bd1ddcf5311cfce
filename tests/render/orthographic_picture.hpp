#pragma once
// The solid tests' empty picture (solid_polygons_test, solid_facet_merge_test,
// sphere_gradient_test): 400 x 400 px, orthographic, 100 px per world unit, looking down -z
// from `eye`.
#include <Eigen/Core>

#include "render/draw_list.hpp"

namespace kinviz::render {

inline DrawList orthographicPicture(const Eigen::Vector3f& eye = {0, 0, 10}) {
  DrawList list;
  list.width = 400;
  list.height = 400;
  list.camera.projection = Projection::Orthographic;
  list.camera.eye = eye;
  list.camera.half_height = 2.0f;
  return list;
}

}  // namespace kinviz::render
