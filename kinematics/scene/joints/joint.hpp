#pragma once
// A frame's joint (docs/scene-format.md, "Frames and joints"): its description as written; the
// reader, which decodes the type and hands the joint's keys to its family; and the builder, which
// expands the joint into the model's nodes below the frame's placement node. The families:
// revolute and prismatic (revolute_prismatic.hpp); planar, spherical and free, with their Euler
// sequences (planar_spherical_free.hpp); rolling and rolling on a circle (rolling.hpp); the
// mobile bases diff_drive, bicycle and ackermann (mobile_base.hpp). A fixed joint adds no node.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/multibody/model.hpp"
#include "kinematics/multibody/rolling_on_circle.hpp"
#include "kinematics/scene/scene_motion.hpp"
#include "kinematics/scene/scene_values.hpp"
#include "kinematics/spatial/euler.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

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
  // revolute, prismatic (scene_dynamics.hpp)
  std::optional<SourceText> damping;
};

/// The nodes a joint's family adds below the frame's placement node.
struct JointNodes {
  /// From the placement down to the frame, each node the child of the one before.
  std::vector<Node> chain;
  /// Extrinsic intermediate frames: nodes hanging from the node before the rotations (parent
  /// -1), or from the previous side node (parent -2).
  std::vector<Node> side;
  std::size_t rotations_from = 0;  ///< index in chain of the first rotation node
};

/// A node of a joint's chain: not a frame, its parent set when the chain is linked.
Node makeNode(const std::string& name, int parent, AxisJoint joint, const Eigen::Vector3d& axis,
              int coordinate);

/// Reads frame["joint"] of the frame `frame_name`: fixed when missing, else a mapping with a
/// type and the keys of that type.
JointDescription readJoint(const YAML::Node& frame, const std::string& frame_name,
                           const YamlReader& r);

/// Expands the joint `j` of `frame` into nodes below `parent_node`, placed by (R, r); the last
/// node carries the frame (frame.node and frame.joint_type are set), intermediate frames are
/// added to the model.
void addJoint(const JointDescription& j, Frame& frame, int parent_node, const Eigen::Matrix3d& R,
              const Eigen::Vector3d& r, BuildContext& b);

}  // namespace kinviz
