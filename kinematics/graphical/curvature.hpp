#pragma once
// The curvature of the motion of a body in planar motion at one instant (relative to I): the
// instantaneous centre P, the acceleration pole Q (the body's point of zero acceleration), the
// inflection circle (the points whose acceleration is along their velocity: their paths have an
// inflection; through P, centre P + a_P / (2 omega^2), diameter |a_P| / omega^2, a_P the
// acceleration of the body's point at P), the second Bresse circle (zero tangential
// acceleration; through P, centre P + z x a_P / (2 alpha), diameter |a_P| / |alpha|), and for
// chosen points the centre of curvature of their path by Euler-Savary: on the line from P
// through the point A, r_PA^2 = r_WA r_CA (signed, along it), W where the line meets the
// inflection circle again. All from the exact velocities and accelerations of the evaluation.

#include <Eigen/Core>
#include <vector>

#include "kinematics/multibody/data.hpp"

namespace kinviz {

struct PathCurvature {
  int point = -1;
  bool straight = false;  ///< the point is on the inflection circle: no finite centre
  bool at_pole = false;   ///< the point is the instantaneous centre: at rest, no path direction
  Eigen::Vector3d I_r_OC = Eigen::Vector3d::Zero();  ///< centre of curvature (Euler-Savary)
  double radius = 0.0;                               ///< |C - A|
};

struct BodyCurvature {
  /// The body turns (omega != 0) and the curvature is defined; false: a translation (or rest),
  /// nothing else is set.
  bool turning = false;
  Eigen::Vector3d I_r_OP = Eigen::Vector3d::Zero();  ///< instantaneous centre
  Eigen::Vector3d I_a_P = Eigen::Vector3d::Zero();   ///< acceleration of the body's point at P
  bool has_acceleration_pole = false;  ///< omega^4 + alpha^2 > 0 (always when turning)
  Eigen::Vector3d I_r_OQ = Eigen::Vector3d::Zero();  ///< acceleration pole
  Eigen::Vector3d inflection_centre = Eigen::Vector3d::Zero();
  double inflection_diameter = 0.0;
  bool has_bresse = false;  ///< alpha != 0: the second Bresse circle is a circle (else a line)
  Eigen::Vector3d bresse_centre = Eigen::Vector3d::Zero();
  double bresse_diameter = 0.0;
  std::vector<PathCurvature> points;  ///< per requested point, in order
};

/// The curvature of frame `frame`'s motion relative to I, and of the paths of `points` (model
/// points on the body: pointOnLink).
BodyCurvature bodyCurvature(const Model& model, const Data& data, int frame,
                            const std::vector<int>& points);

}  // namespace kinviz
