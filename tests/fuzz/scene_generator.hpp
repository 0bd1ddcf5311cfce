#pragma once
// A generator of valid-looking scenes for the fuzz driver's `generated` target: random trees of
// every joint type (fixed, revolute, prismatic, planar, spherical, free, rolling, rolling on a
// circle), mobile bases (diff_drive, bicycle, ackermann) with followers, motions (expressions,
// keyframes, follow, simulate) with edge values now and then, inertias, closed loops (four-bars,
// Grashof or not), quadrotors, points, vectors, bodies, what to show, annotations, styles,
// labels, cameras and panels. Most scenes it writes are valid, so that the inputs reach the
// evaluator, the scene view, label placement and the backends; a few carry one mistake or one
// extreme value, the kind a user writes.

#include <string>
#include <vector>

#include "tests/fuzz/fuzz_rng.hpp"

namespace kinviz::fuzz {

/// A generated scene and the names an option set may refer to.
struct GeneratedScene {
  std::string yaml;
  std::vector<std::string> frames;       ///< declared frames (I not included)
  std::vector<std::string> coordinates;  ///< coordinates named in the scene
  std::vector<std::string> points;
  double start = 0, end = 1;
  bool planar = true;
  bool panels = false;
};

/// The scene that `rng` draws (the same seed gives the same text).
GeneratedScene generateScene(Rng& rng);

}  // namespace kinviz::fuzz
