#pragma once
// The slider-crank of slider_crank.yaml with mass (crank r = 0.3, rod l = 1.0, slider 2 kg along
// x, the rod's end closing the loop on the slider), the crank's motion filled in. Shared by
// loop_dynamics_test (the crank simulated) and loop_inverse_dynamics_test (the crank scripted).

#include <string>

namespace kinviz {

/// The scene's text: `head` (time and simulation keys) first, then the mechanism with `crank`
/// as the crank's motion (a YAML value: an expression in quotes or a {simulate: ...} mapping).
inline std::string sliderCrankScene(const std::string& crank, const std::string& head) {
  return "parameters: {r: 0.3, l: 1.0}\n" + head + R"yaml(
frames:
  - name: crank
    joint: {type: revolute, axis: z, coordinate: theta, motion: )yaml" +
         crank + R"yaml(}
  - name: rod
    parent: crank
    position: [r, 0, 0]
    joint: {type: revolute, axis: z, coordinate: phi, motion: {solve: -0.3}}
  - name: slider
    joint: {type: prismatic, axis: x, coordinate: s, motion: {solve: 1.2}}
loops:
  - name: rod_slider
    a: {frame: rod, position: [l, 0, 0]}
    b: {frame: slider}
bodies:
  - {frame: crank, shape: link, to: [r, 0, 0], width: 0.07, mass: 0.8}
  - {frame: rod, shape: link, to: [l, 0, 0], width: 0.05, mass: 1.2}
  - {frame: slider, shape: box, size: [0.28, 0.16, 0.08], mass: 2.0}
show: {planar: true}
)yaml";
}

}  // namespace kinviz
