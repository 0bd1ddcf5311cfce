#pragma once
// What the builders of the scene file's key families share while a SceneDescription becomes a
// Scene (scene_builder.hpp): the scene built so far, the --set overrides, the number compiler
// (numbers and expressions of the parameters), the name lookups of frames and points, and the
// records of the coordinates (where each motion is written, what waits until every coordinate
// exists). Errors are SceneError at the description's source locations.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include "kinematics/motion/expression.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

struct SceneDescription;

/// Compiles a number as the model builder does (parameters, `deg`); throws SceneError.
using NumberCompiler = std::function<double(const SourceText& text, const std::string& what)>;

/// A `follow:` motion, resolved once every coordinate and mobile base exists.
struct PendingFollow {
  int coordinate;
  SourceText target;
};

/// A simulated coordinate's force, compiled once every coordinate exists (it may read them all).
struct PendingForce {
  int coordinate;
  SourceText text;
  std::string what;
};

/// Where a rolling joint's wheel touches its track: a fixed point of one of the joint's own
/// nodes (the carrier), for the points written `contact: W`.
struct RollingContactSite {
  std::string node;                                    ///< the node's name (W.travel, W.carrier)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< in that node
};

/// One build of a scene: its description, the scene so far, and the tools every family's
/// builder uses.
struct BuildContext {
  BuildContext(const SceneDescription& description, const std::vector<Override>& overrides);

  /// Throws the SceneError `message` at `at` in the scene file.
  [[noreturn]] void fail(const SourceLocation& at, const std::string& message) const;

  // -------------------------------------------------------------------------------------------
  // Parameters and --set
  // -------------------------------------------------------------------------------------------

  /// The names an expression may use besides t, pi and e, sorted (for "did you mean").
  std::vector<std::string> parameterNames() const;
  /// The override `--set name=...`, or nullptr.
  const Override* findOverride(const std::string& name) const;
  /// An error in the value of `--set NAME=VALUE`, placed at its column in "NAME=VALUE" (the
  /// value's first column when the error has none of its own).
  static SceneError overrideError(const std::string& name, const SceneError& e);
  /// " (with --set a=1, --set b=2)" when the scene was changed by overrides (an error found in
  /// the file may be caused by them), else "".
  std::string overridesNote() const;

  // -------------------------------------------------------------------------------------------
  // The number compiler
  // -------------------------------------------------------------------------------------------

  /// The text compiled as an expression of the parameters and t (a force law of the
  /// coordinates with `law`, an expression of `symbols`' state when given); errors point at the
  /// column inside it.
  Expression expression(const SourceText& node, const std::string& what, bool law = false,
                        const ExpressionSymbols* symbols = nullptr) const;
  /// A constant: a number or an expression of parameters (not of t), finite.
  double number(const SourceText& node, const std::string& what) const;
  /// number(node), greater than 0.
  double positive(const SourceText& node, const std::string& what) const;
  /// The vector's components as numbers (a missing z is 0).
  Eigen::Vector3d vec3(const SourceVector& node, const std::string& what) const;
  /// The unit vector of an axis letter or a non-zero vector.
  Eigen::Vector3d axisOrVector(const AxisDescription& node, const std::string& what) const;
  /// R of an axis and angle or of Euler angles.
  Eigen::Matrix3d rotation(const RotationDescription& node, const std::string& what) const;
  /// number() for the families that take a NumberCompiler.
  NumberCompiler numberCompiler() const;

  // -------------------------------------------------------------------------------------------
  // Names
  // -------------------------------------------------------------------------------------------

  /// The index of the frame named by `node` among those built; else an error with a "did you
  /// mean".
  int frameRef(const SourceText& node, const std::string& what) const;
  /// The index of the point named by `node` among those built; else an error with a "did you
  /// mean".
  int pointRef(const SourceText& node, const std::string& what) const;
  /// What to say of an unknown frame or point `name`: the contact point of a rolling joint when
  /// it names a part of one (W.carrier, W.contact), else a "did you mean" among `names`.
  std::string rollingHint(const std::string& name, const std::vector<std::string>& names) const;

  // -------------------------------------------------------------------------------------------
  // State
  // -------------------------------------------------------------------------------------------

  const SceneDescription& description;
  const std::string source;  ///< the file name for messages
  const std::vector<Override>& overrides;
  std::set<std::string> used_overrides;
  std::set<int> overridden;  ///< coordinates whose motion comes from --set
  Scene scene;
  std::vector<PendingFollow> follows;
  std::vector<PendingForce> forces;
  std::vector<SourceLocation> coordinate_at;  ///< where each coordinate's motion is written
  std::vector<SourceLocation> base_at;        ///< the joint of each mobile base
  std::unordered_set<std::string> coordinate_names;
  std::map<std::string, RollingContactSite, std::less<>> rolling_contacts;  ///< by frame name
};

}  // namespace kinviz
