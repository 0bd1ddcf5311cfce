#pragma once
// The joints between the links of a planar mechanism, as Kennedy's construction sees them: a
// link is a frame with every frame welded to it (a fixed joint), and two links meet at a pin (a
// revolute joint about z, or a loop closed in x and y), a slider (a prismatic joint in the xy
// plane) or a rolling contact (a wheel rolling on a line or a circle). Also whether a scene's
// motion is planar (in the xy plane of I) at all, and whether a point lies on a link.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// A frame's link: the frame it is welded to through fixed joints only (the link's root, itself
/// when its own joint moves), and where the frame sits on the root (R_LF, L_r_LF).
struct LinkPlacement {
  int root = 0;
  Eigen::Matrix3d R_LF = Eigen::Matrix3d::Identity();
  Eigen::Vector3d L_r_LF = Eigen::Vector3d::Zero();
};

/// The link of frame `frame` (0, the inertial frame, is the ground's root).
LinkPlacement linkOf(const Model& model, int frame);

/// One joint between two links (their roots). A pin is at L_r_a on link a and at L_r_b on link b
/// (the same point); a slider lets b slide on a along `a_axis` (unit, in a's root coordinates);
/// a rolling contact has its centre where the two touch (found from the motion).
struct LinkJoint {
  enum class Kind { Pin, Slider, Rolling };
  Kind kind = Kind::Pin;
  int a = 0, b = 0;  ///< link roots (frame indices)
  Eigen::Vector3d L_r_a = Eigen::Vector3d::Zero(), L_r_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_axis = Eigen::Vector3d::UnitX();
  int frame = -1;  ///< the frame whose joint it is, or -1 for a loop
  int loop = -1;   ///< the loop, or -1
};

/// Every pin, slider and rolling contact of the model: the joints of the frames, then the loops
/// closed in both x and y. A planar joint (three coordinates) joins nothing.
std::vector<LinkJoint> linkJoints(const Model& model);

/// The first frame whose motion leaves the xy plane of I (a rotation about an axis other than z,
/// a slide with a z component, a placement that tilts z, a spherical or free joint, a
/// quadrotor), or nullopt when every motion is planar.
std::optional<int> firstSpatialFrame(const Model& model);

/// Whether point `point` lies on link `frame`: fixed to the link itself (or a frame welded to
/// it), or at a pin joining the point's link to it.
bool pointOnLink(const Model& model, int point, int frame);

}  // namespace kinviz
