#pragma once
// The terms of a point's velocity and acceleration relative to a base body A and a base point B
// fixed to A (A's origin unless one is chosen), as the course writes them:
//   v_Q = v_B + omega x r_BQ + v_rel
//   a_Q = a_B + alpha x r_BQ + omega x (omega x r_BQ) + 2 omega x v_rel + a_rel
// with omega, alpha A's angular velocity and acceleration and v_rel, a_rel the velocity and
// acceleration of Q as seen in A. The first three acceleration terms are the transport
// acceleration (that of the point of A where Q is), 2 omega x v_rel the Coriolis term.
//
// When A is Q's own frame v_rel = a_rel = 0 (the rigid-body formulas). When A is on the chain
// from I to Q's frame and no coordinate that moves A also moves a joint below it, v_rel and
// a_rel come from the forward kinematics with A's coordinates held at their values (their rates
// and accelerations zero): A then rests where it is and Q's motion is its motion as seen in A,
// computed apart from the totals, so the terms summing to the totals is a check. Otherwise
// (relative_computed false) they are the remainders of the totals.

#include <Eigen/Core>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// The base of a decomposition: a frame A and a point fixed to it, at A_r_AB in A.
struct TermsBase {
  int frame = 0;
  Eigen::Vector3d A_r_AB = Eigen::Vector3d::Zero();
};

/// Every term in I.
struct PointTerms {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();      ///< r_BQ
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  ///< of A
  Eigen::Vector3d alpha = Eigen::Vector3d::Zero();  ///< of A
  Eigen::Vector3d v_base = Eigen::Vector3d::Zero(), omega_x_r = Eigen::Vector3d::Zero(),
                  v_rel = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_base = Eigen::Vector3d::Zero(), alpha_x_r = Eigen::Vector3d::Zero(),
                  centripetal = Eigen::Vector3d::Zero(), coriolis = Eigen::Vector3d::Zero(),
                  a_rel = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
  bool relative_computed = true;  ///< v_rel, a_rel from the held forward kinematics (see above)
  Eigen::Vector3d transport() const { return a_base + alpha_x_r + centripetal; }
};

/// Whether frame A is `frame` or on the chain from I to it, with none of A's coordinates moving
/// a node below A as well (the case where v_rel, a_rel are computed on their own).
bool relativeMotionComputable(const Model& model, int base_frame, int frame);

/// The terms of the point `point` (index into model.points) at the evaluated state `data`.
PointTerms pointTerms(const Model& model, const Data& data, const TermsBase& base, int point);

}  // namespace kinviz
