#pragma once
// A scene: the mechanism model plus what the pictures show (bodies, layers, camera hints),
// read from a YAML scene file (docs/scene-format.md).

#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kinematics/annotation.hpp"
#include "kinematics/element_style.hpp"
#include "kinematics/model.hpp"

namespace kinviz {

/// Bad scene input: what() is "file:line:col: message" (line and column 1-based).
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, int line, int column, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

/// A scene that cannot be evaluated at some time: a motion that is not finite there, or a time
/// beyond a documented limit (docs/limits.md). what() is "file:line:col: message" at the
/// scene element concerned; an input error like SceneError.
class EvaluationError : public SceneError {
 public:
  using SceneError::SceneError;
};

using Rgba = std::array<float, 4>;

/// Body shapes of the scene format.
enum class BodyShape { Box, Cylinder, Sphere, Capsule, Cone, Link };

/// The name of a shape as written in scene files ("capsule", ...).
const char* bodyShapeName(BodyShape shape);

/// A solid attached to a frame. Link: a bar from `from` to `to` (frame coordinates) of the
/// given width. Others: the shape of render/draw_list.hpp with `size`, placed by (R, offset).
struct BodySpec {
  std::string name;
  int frame = 0;
  BodyShape shape = BodyShape::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::UnitX();
  double width = 0.08;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Rgba color{0.36f, 0.55f, 0.85f, 1.0f};
};

/// v_Q = v_P + omega x r_PQ drawn as a vector sum at Q.
struct VelocitySum {
  int point = -1;  ///< Q
  int base = -1;   ///< P
  int frame = 0;   ///< the body both are fixed to (its omega)
};

/// Which quantities the pictures draw.
/// What the dynamics layer draws (render/dynamics_view.hpp).
struct DynamicsDisplay {
  std::vector<int> torques;         ///< coordinates: joint torques (revolute) or forces (prismatic)
  std::vector<int> gravity_forces;  ///< frames: m_i g at their centre of mass
  bool centre_of_mass = false;      ///< the whole mechanism's centre of mass
  double torque_scale = 0.1;        ///< radians of arc per N m (revolute), world units per N
  double force_scale = 0.02;        ///< world units per N (gravity forces, reactions)
  /// Loop reactions at the closing joints: on both ends' bodies, or only on these frames.
  bool constraint_reactions = false;
  std::vector<int> reaction_frames;  ///< empty: both ends of every loop
};

struct DisplaySpec {
  std::vector<int> frames;  ///< triads (frame indices)
  double frame_size = 0.3;  ///< triad axis length (world units)
  bool labels = true;
  bool vectors = true;  ///< the scene's declared vectors
  std::vector<int> points;
  std::vector<int> velocity;          ///< points
  std::vector<int> acceleration;      ///< points
  std::vector<int> angular_velocity;  ///< frames
  std::vector<VelocitySum> velocity_sums;
  std::vector<int> traces;                     ///< points
  std::vector<int> icr;                        ///< frames (relative to I)
  std::vector<std::pair<int, int>> centrodes;  ///< (frame, relative_to)
  std::vector<int> instant_centres;  ///< frames of one planar mechanism (all pairs; 0 = ground)
  std::vector<int> screw_axes;       ///< frames
  bool grid = true;
  double velocity_scale = 0.25;          ///< world units per m/s
  double acceleration_scale = 0.08;      ///< world units per m/s^2
  double angular_velocity_scale = 0.25;  ///< world units per rad/s
  bool scale_in_pixels = false;          ///< the scales are pixels (not world units) per unit
  bool planar = true;  ///< the mechanism moves in the xy plane (orthographic front view)
  DynamicsDisplay dynamics;
};

/// Camera hints; anything unset is chosen by auto-framing.
struct CameraSpec {
  std::optional<bool> orthographic;
  std::optional<Eigen::Vector3d> eye;
  std::optional<Eigen::Vector3d> target;
  std::optional<Eigen::Vector3d> up;
  std::optional<double> half_height;
  double fovy_deg = 35.0;
  double azimuth_deg = -60.0;   ///< orbit: around I's z axis, from +x
  double elevation_deg = 25.0;  ///< orbit: above the xy plane
  double margin = 0.04;         ///< auto-framing: free band on every side, fraction of min(W, H)
  /// A still figure is framed on this frame's part only (render/framing_focus.hpp).
  std::optional<int> focus;
};

/// One panel of a figure made of panels (`panels:` in the scene file, scene_panels.hpp): the
/// picture at `time` with its own triads, faded triads, layers, camera orbit and caption.
struct ScenePanel {
  double time = 0.0;
  std::optional<std::vector<int>> frames;  ///< triads drawn (default: the scene's show.frames)
  std::vector<int> ghosts;                 ///< triads drawn faded (e.g. the previous frame)
  std::string caption;                     ///< label markup under the panel ("" none)
  /// Instead of `caption`: the panel's time, "t = 0.50 s" with this many decimals (the panels
  /// of `figure --panels`).
  std::optional<int> time_caption;
  std::optional<std::string> arrow;  ///< an arrow from the previous panel, this label
  /// Layers to leave out (names of --hide, checked by the figure), with their place in the file.
  std::vector<std::pair<std::string, SourceLocation>> hide;
  std::optional<double> azimuth_deg, elevation_deg;  ///< camera orbit (default the scene's)
  /// Drawn in this panel only, after the scene's own annotations (drawn in every panel).
  std::vector<Annotation> annotations;
};

/// The panels of a figure: a title over them and the panels in rows of `columns` (0: one row).
struct ScenePanels {
  std::string title;
  int columns = 0;
  std::vector<ScenePanel> panels;  ///< empty: the scene's figure is one picture
};

/// A loaded scene.
struct Scene {
  std::string name;
  std::string title;
  std::string description;
  std::string source;  ///< file name or "builtin:NAME" for messages
  std::map<std::string, double, std::less<>> parameters;
  Model model;
  std::vector<BodySpec> bodies;
  DisplaySpec show;
  CameraSpec camera;
  double fps = 30.0;
  std::vector<double> figure_times;     ///< default times of `kinviz figure`
  std::vector<Annotation> annotations;  ///< the figure's annotations (annotation.hpp)
  ScenePanels panels;                   ///< `kinviz figure` as panels (scene_panels.hpp)
  SceneStyles styles;                   ///< per-element drawing styles (element_style.hpp)
};

/// One `--set NAME=VALUE`: a parameter value or, for a coordinate, a new motion expression.
struct Override {
  std::string name;
  std::string value;
};

/// Parses a scene from YAML text; `source` names it in error messages. Throws SceneError.
Scene parseScene(const std::string& yaml, const std::string& source,
                 const std::vector<Override>& overrides = {});

/// Reads and parses a scene file. Throws SceneError (also when the file cannot be read).
Scene loadSceneFile(const std::string& path, const std::vector<Override>& overrides = {});

}  // namespace kinviz
