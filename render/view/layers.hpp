#pragma once
// The layers of a picture: what each shows, the switches of one picture (Layers) and the one
// table of their names the command line, the viewer's panel and its state dump use.

#include <vector>

namespace kinviz::render {

/// Which layers a picture shows (each only where the scene asks for it).
struct Layers {
  bool bodies = true;
  bool frames = true;
  bool labels = true;
  bool points = true;
  bool vectors = true;  ///< position vectors
  bool velocity = true;
  bool acceleration = true;
  bool angular_velocity = true;
  bool traces = true;
  bool icr = true;
  bool centrodes = true;
  bool grid = true;
  bool legend = true;
  bool annotations = true;
  bool dynamics = true;  ///< joint torques, gravity forces, centres of mass (dynamics_view.hpp)
};

/// One layer of a picture: its name (for --hide, the viewer's state), the Layers member that
/// switches it, its label in the viewer's panel and what it shows.
struct LayerInfo {
  const char* name;
  bool Layers::*member;
  const char* label;
  const char* description;
};

/// Every layer, in a fixed order: the one table the command line, the viewer's panel and its
/// state dump use.
const std::vector<LayerInfo>& layerTable();

}  // namespace kinviz::render
