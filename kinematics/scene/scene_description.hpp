#pragma once
// A scene file as written, before any meaning is given to it: the plain description that the
// YAML reader (scene_yaml.cpp) produces and the model builder (scene_builder.cpp) turns into a
// Model and a Scene. Every value keeps where it was written (line and column, 1-based), so the
// builder reports its errors there. Numbers stay text: they are expressions of the scene
// parameters, compiled by the builder. Names and keywords (joint types, shapes, axes, yes/no)
// are already decoded into enums, and the structure (which keys, lists, mappings) is checked.

#include <Eigen/Core>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/motion/keyframes.hpp"
#include "kinematics/multibody/rolling_on_circle.hpp"
#include "kinematics/scene/figure/annotation_description.hpp"
#include "kinematics/scene/figure/style_description.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/spatial/euler.hpp"
#include "kinematics/spatial/rotation.hpp"

namespace kinviz {

/// Longest name or label (frames, points, vectors, bodies, loops, coordinates, parameters) and
/// longest title or description, in bytes (docs/limits.md).
inline constexpr std::size_t kMaxNameLength = 256;
inline constexpr std::size_t kMaxTextLength = 4096;

/// `text` for a one-line message: itself up to 60 bytes, else its first 57 and "...".
inline std::string excerpt(const std::string& text) {
  return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}

/// A scalar as written: a number or expression (compiled by the builder) or a name.
struct SourceText {
  std::string text;
  SourceLocation at;
  bool quoted = false;  ///< written in quotes: the text starts one column after `at`
};

/// A list of 2 or 3 numbers [x, y(, z)].
struct SourceVector {
  std::vector<SourceText> components;
  SourceLocation at;
};

/// An axis: a letter x, y, z or a vector (normalised by the builder).
struct AxisDescription {
  std::optional<Axis> named;
  SourceVector vector;  ///< when not named
  SourceLocation at;
};

/// rotation: {axis: z, angle: 30 deg} or {euler: zxz, angles: [a, b, c]}.
struct RotationDescription {
  bool axis_angle = true;
  AxisDescription axis;
  SourceText angle;
  EulerSequence sequence;
  SourceVector angles;
  SourceLocation at;
};

/// A colour: a name or '#rrggbb' (decoded), or a list [r, g, b(, a)] of numbers.
struct ColorDescription {
  std::optional<std::array<float, 4>> fixed;
  std::vector<SourceText> components;
  SourceLocation at;
};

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

/// A frame's own mass: inertia: {mass: m, com: [x, y, z], tensor: [...]} (scene_dynamics_yaml).
struct InertiaDescription {
  SourceText mass;
  std::optional<SourceVector> com;
  std::vector<SourceText> tensor;  ///< 3 (principal Ixx Iyy Izz), 6 (+ Ixy Ixz Iyz) or 9 (rows)
  SourceLocation tensor_at;
  SourceLocation at;
};

/// A frame's joint; which fields are used depends on the type.
struct JointDescription {
  JointType type = JointType::Fixed;
  SourceLocation at;  ///< the joint mapping (the frame when there is no joint)
  // revolute, prismatic, rolling
  std::optional<AxisDescription> axis;
  std::optional<SourceText> coordinate;
  MotionDescription motion;
  // planar, spherical, free
  std::optional<std::vector<SourceText>> coordinates;
  std::vector<MotionDescription> motions;  ///< one per coordinate (None when not given)
  EulerSequence sequence = kTaitBryanZyx;
  bool intermediate_frames = false;
  // rolling, rolling_on_circle
  SourceText radius;
  std::optional<AxisDescription> along;
  SourceText circle_radius;  ///< rolling_on_circle: R of the fixed circle
  RollingSide side = RollingSide::Outside;
  // diff_drive, bicycle, ackermann
  SourceText track, wheelbase, wheel_radius;
  SourceText input_a, input_b;  ///< left, right wheel speeds / speed, steering
  std::optional<SourceVector> initial;
  // revolute, prismatic (scene_dynamics_yaml)
  std::optional<SourceText> damping;
};

struct FrameDescription {
  SourceText name;
  std::optional<SourceText> label;
  std::optional<SourceText> parent;
  std::optional<SourceVector> position;
  std::optional<RotationDescription> rotation;
  JointDescription joint;
  std::optional<InertiaDescription> inertia;  ///< (scene_dynamics_yaml)
  SourceLocation at;
};

struct PointDescription {
  SourceText name;
  std::optional<SourceText> label;
  std::optional<SourceText> frame;
  std::optional<SourceVector> position;
};

struct VectorDescription {
  std::optional<SourceText> name, label, in;
  SourceText from, to;
};

struct BodyDescription {
  std::optional<SourceText> name;
  SourceText frame;
  BodyShape shape = BodyShape::Box;
  std::optional<SourceVector> size, from, to, position;
  std::optional<SourceText> radius, length, width;
  std::optional<RotationDescription> rotation;
  std::optional<ColorDescription> color;
  std::optional<SourceText> mass, density;  ///< (scene_dynamics_yaml)
  SourceLocation at;
};

struct LoopDescription {
  std::string name;
  SourceText frame_a, frame_b;
  std::optional<SourceVector> a, b;
  std::optional<std::vector<Axis>> components;
};

/// A list of names or 'all'.
struct NameList {
  bool all = false;
  std::vector<SourceText> names;
};

/// The dynamics keys of `show` (scene_dynamics_yaml.hpp): torques, gravity forces, centre of mass.
struct ShowDynamicsDescription {
  std::optional<NameList> torques, gravity_forces;  ///< coordinates; frames
  std::optional<NameList> constraint_reactions;     ///< true (all), false (none) or frames
  SourceLocation constraint_reactions_at;
  std::optional<bool> centre_of_mass;
  std::optional<SourceText> torque_scale, force_scale;
};

struct ShowDescription {
  bool present = false;
  ShowDynamicsDescription dynamics;
  std::optional<NameList> frames, points, velocity, acceleration, angular_velocity, traces, icr,
      instant_centres, screw_axis;
  struct VelocitySum {
    SourceText point, base, frame;
  };
  std::optional<std::vector<VelocitySum>> velocity_sum;
  struct Centrode {
    SourceText frame;
    std::optional<SourceText> relative_to;
  };
  std::optional<std::vector<Centrode>> centrodes;
  std::optional<SourceText> frame_size;
  std::optional<bool> labels, vectors, grid, planar, scale_in_pixels;
  std::optional<SourceText> velocity_scale, acceleration_scale, angular_velocity_scale;
};

struct CameraDescription {
  std::optional<bool> orthographic;
  std::optional<SourceVector> eye, target, up;
  std::optional<SourceText> half_height, fov, azimuth, elevation, margin;
  std::optional<SourceText> focus;  ///< a frame name
};

struct TimeDescription {
  bool present = false;
  SourceLocation at;
  std::optional<SourceText> start, end, fps, step;
  std::vector<SourceText> figure;
};

/// A whole scene file as written.
struct PanelsDescription;  // scene_panels.hpp

struct SceneDescription {
  std::string source;  ///< the file name (or "builtin:NAME") for messages
  std::optional<std::string> name, title, description;
  std::vector<std::pair<SourceText, SourceText>> parameters;  ///< (name, value) in file order
  TimeDescription time;
  std::vector<FrameDescription> frames;
  std::vector<PointDescription> points;
  std::vector<VectorDescription> vectors;
  std::vector<BodyDescription> bodies;
  std::vector<LoopDescription> loops;
  SourceLocation loops_at;
  bool has_loops = false;
  ShowDescription show;
  CameraDescription camera;
  std::optional<SourceVector> gravity;  ///< (scene_dynamics_yaml)
  /// simulation: {integrator: rk4 | semi_implicit_euler, step: h} (scene_dynamics_yaml)
  std::optional<SourceText> integrator, simulation_step;
  /// quadrotors: one mapping each, flattened to key paths ("mass", "control.position.1"); the
  /// path "" holds the mapping's own place (scene_quadrotor)
  std::vector<std::map<std::string, SourceText>> quadrotors;
  std::vector<AnnotationDescription> annotations;   ///< (scene_annotations_yaml)
  std::shared_ptr<const PanelsDescription> panels;  ///< panels: (scene_panels.hpp)
  StylesDescription styles;                         ///< (scene_style_yaml)
};

}  // namespace kinviz
