#include "render/view/layers.hpp"

namespace kinviz::render {

const std::vector<LayerInfo>& layerTable() {
  static const std::vector<LayerInfo> table = {
      {"bodies", &Layers::bodies, "bodies", "the shaded solids"},
      {"frames", &Layers::frames, "frames", "frame triads and their names"},
      {"labels", &Layers::labels, "labels", "every label on a point, frame or arrow"},
      {"points", &Layers::points, "points", "the scene's points and their names"},
      {"vectors", &Layers::vectors, "vectors", "the scene's position vectors"},
      {"velocity", &Layers::velocity, "velocity", "velocity arrows and velocity sums"},
      {"acceleration", &Layers::acceleration, "accel.", "acceleration arrows"},
      {"angular_velocity", &Layers::angular_velocity, "angular vel.", "angular velocity arrows"},
      {"traces", &Layers::traces, "traces", "the points' trajectories"},
      {"icr", &Layers::icr, "ICR", "instantaneous centres of rotation"},
      {"centrodes", &Layers::centrodes, "centrodes", "fixed and moving centrodes"},
      {"grid", &Layers::grid, "grid", "the ground grid"},
      {"legend", &Layers::legend, "legend", "the legend of colours"},
      {"annotations", &Layers::annotations, "annotations",
       "angle arcs, dimensions, supports, free text, title and caption"},
      {"dynamics", &Layers::dynamics, "dynamics", "joint torques, gravity forces, centre of mass"}};
  return table;
}

}  // namespace kinviz::render
