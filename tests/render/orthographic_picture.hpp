#pragma once
// The render tests' empty picture: WIDTH x HEIGHT px, orthographic, 100 px per world unit,
// looking down -z from `eye` at the origin (which is at the picture's centre).
#include <Eigen/Core>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

inline DrawList orthographicPicture(int width, int height,
                                    const Eigen::Vector3f& eye = {0, 0, 10}) {
  DrawList list;
  list.width = width;
  list.height = height;
  list.camera.projection = Projection::Orthographic;
  list.camera.eye = eye;
  list.camera.half_height = float(height) / 200.0f;
  return list;
}

}  // namespace kinviz::render
