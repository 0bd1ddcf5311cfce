#pragma once
// The scene format's quadrotors (docs/scene-format.md, "Quadrotors"):
//
//   quadrotors:
//     - frame: body                    # a frame with a free joint: its six coordinates are flown
//       mass: 0.5                      # kg
//       inertia: [Ixx, Iyy, Izz]       # principal moments about the centre of mass (kg m^2)
//       arm: 0.3                       # centre to rotor (m)
//       drag: 0.02                     # rotor drag torque per unit thrust (m)
//       max_thrust: 4                  # optional: each rotor's thrust capped to [0, 4] N
//       start: {position: [x, y, z], velocity: [vx, vy, vz], yaw: psi}
//       let: {NAME: "expression", ...} # optional intermediate results, in order
//       thrust: "u1"                   # total thrust (N) and moment about C in B (N m) ...
//       torque: ["u2x", "u2y", "u2z"]
//       rotors: ["f1", "f2", "f3", "f4"]   # ... or the four rotor thrusts (N)
//
// The inputs are expressions of t, the parameters and the state (quadrotor_law.hpp).
//
// readQuadrotors checks the structure into the description (key paths to their text); the
// builder part gives them meaning and marks the frame's coordinates Flown. Errors are
// SceneError at the offending place.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

#include "kinematics/motion/expression.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct SceneDescription;

inline constexpr const char* kQuadrotorsKey = "quadrotors";

/// Reads root["quadrotors"] into d.quadrotors.
void readQuadrotors(const YAML::Node& root, SceneDescription& d, const YamlReader& r);

using QuadrotorNumber = std::function<double(const SourceText& text, const std::string& what)>;
/// Compiles an expression of the quadrotor's inputs with `symbols` (errors at their place).
using QuadrotorExpression = std::function<Expression(
    const SourceText& text, const std::string& what, const ExpressionSymbols* symbols)>;

/// Builds scene.model.quadrotors (after the frames and the dynamics keys).
void buildQuadrotors(const SceneDescription& d, Scene& scene, const QuadrotorNumber& number,
                     const QuadrotorExpression& expression);

}  // namespace kinviz
