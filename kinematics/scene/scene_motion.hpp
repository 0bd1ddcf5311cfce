#pragma once
// The motion of a coordinate (docs/scene-format.md, "Motion of a coordinate"): a number or an
// expression of t, keyframes, a follow of another coordinate or of a mobile base's signal, an
// unknown solved by the loops ({solve: guess}) or a motion simulated by the dynamics ({simulate:
// ...}, scene_dynamics.hpp). Read into a MotionDescription; built into the model's Coordinates as
// the joints add them (a `--set` of the coordinate replacing its motion), follows resolved and
// forces compiled once every coordinate exists, and every motion checked finite over the time
// span.

#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/motion/keyframes.hpp"
#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

/// The motion of one coordinate.
struct MotionDescription {
  enum class Kind { None, Expression, Keyframes, Follow, Solve, Simulate };
  Kind kind = Kind::None;  ///< None: no motion given (constant 0)
  bool given = false;      ///< the key was written (perhaps empty); `at` is its place
  SourceLocation at;
  SourceText expression;                        ///< Expression; Solve: the initial guess
  std::vector<std::array<SourceText, 2>> keys;  ///< Keyframes: [time, value]
  Interpolation interpolation = Interpolation::Cubic;
  SourceText follow;  ///< Follow: the signal or coordinate name
  std::optional<SourceText> scale, offset;
  std::optional<SourceText> rate, force;  ///< Simulate: initial rate, applied force of t
};

/// Reads a motion: a number or expression, {keyframes, interpolation}, {follow, scale, offset},
/// {solve} or {simulate, rate, force}; a missing node is no motion.
MotionDescription readMotion(const YAML::Node& node, const std::string& what, const YamlReader& r);

/// Adds the coordinate `name` moving by `motion` (or by its `--set` expression) to the model
/// and returns its index; `where` (the joint) stands for a motion not written.
int addCoordinate(const std::string& name, const MotionDescription& motion,
                  const SourceLocation& where, const std::string& what, BuildContext& b);

/// Resolves the follows addCoordinate recorded: a mobile base's signal (BASE.SIGNAL) or a
/// coordinate with a motion of its own; call once every frame is built.
void resolveFollows(BuildContext& b);

/// Compiles the force laws of the simulated coordinates; call once every frame is built.
void compileForces(BuildContext& b);

/// Checks every expression motion and every mobile base's inputs finite at samples over the
/// time span; errors name the first bad time at the motion's place (or at its --set).
void checkMotions(const BuildContext& b);

}  // namespace kinviz
