#include "kinematics/forward_kinematics.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace kinviz {

namespace {

// R * (rotation by q about a unit axis). About a coordinate axis only two columns of R change
// (R Rz(q) = [c r0 + s r1, c r1 - s r0, r2]); other axes use Rodrigues.
Eigen::Matrix3d rotateAbout(const Eigen::Matrix3d& R, const Eigen::Vector3d& axis, double q) {
  const double c = std::cos(q), s = std::sin(q);
  Eigen::Matrix3d out;
  if (axis == Eigen::Vector3d::UnitZ()) {
    out << c * R.col(0) + s * R.col(1), c * R.col(1) - s * R.col(0), R.col(2);
  } else if (axis == Eigen::Vector3d::UnitX()) {
    out << R.col(0), c * R.col(1) + s * R.col(2), c * R.col(2) - s * R.col(1);
  } else if (axis == Eigen::Vector3d::UnitY()) {
    out << c * R.col(0) - s * R.col(2), R.col(1), c * R.col(2) + s * R.col(0);
  } else {
    out = R * Eigen::AngleAxisd(q, axis).toRotationMatrix();
  }
  return out;
}

}  // namespace

void forwardKinematics(const Model& model, Data& data) {
  static const NodeState kInertial{};
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const Node& n = model.nodes[i];
    const NodeState& p = n.parent >= 0 ? data.nodes[n.parent] : kInertial;
    NodeState& s = data.nodes[i];
    // Placement on the parent, R_IN0 = R_IP R_PN0 and I_r = R_IP P_r_PN0 (from the parent's
    // origin to the node's); joint nodes have the identity / zero placement, which costs nothing.
    const Eigen::Matrix3d R_IN0 = n.R_placement == Eigen::Matrix3d::Identity()
                                      ? p.R_IN
                                      : Eigen::Matrix3d(p.R_IN * n.R_placement);
    Eigen::Vector3d I_r = n.r_placement.isZero(0.0) ? Eigen::Vector3d::Zero()
                                                    : Eigen::Vector3d(p.R_IN * n.r_placement);
    const Jet q = n.coordinate >= 0 ? data.q[n.coordinate] : Jet{};
    s.I_omega_IN = p.I_omega_IN;
    s.I_alpha_IN = p.I_alpha_IN;
    Eigen::Vector3d I_v_rel = Eigen::Vector3d::Zero(), I_a_rel = Eigen::Vector3d::Zero();
    if (n.joint == AxisJoint::Revolute) {
      s.R_IN = rotateAbout(R_IN0, n.axis, q.v);
      const Eigen::Vector3d I_axis = R_IN0 * n.axis;
      s.I_omega_IN += I_axis * q.d;
      s.I_alpha_IN += I_axis * q.dd + p.I_omega_IN.cross(I_axis * q.d);
    } else if (n.joint == AxisJoint::Prismatic) {
      s.R_IN = R_IN0;
      const Eigen::Vector3d I_axis = R_IN0 * n.axis;
      I_r += I_axis * q.v;
      I_v_rel = I_axis * q.d;  // velocity relative to the parent frame, in I
      I_a_rel = I_axis * q.dd;
    } else {
      s.R_IN = R_IN0;
    }
    const Eigen::Vector3d wxr = p.I_omega_IN.cross(I_r);
    s.I_r_ON = p.I_r_ON + I_r;
    s.I_v_N = p.I_v_N + wxr + I_v_rel;
    s.I_a_N = p.I_a_N + p.I_alpha_IN.cross(I_r) + p.I_omega_IN.cross(wxr) +
              2.0 * p.I_omega_IN.cross(I_v_rel) + I_a_rel;
  }
}

NodeState frameState(const Model& model, const Data& data, int frame) {
  const int node = model.frames[frame].node;
  return node >= 0 ? data.nodes[node] : NodeState{};
}

PointState pointState(const Model& model, const Data& data, int frame,
                      const Eigen::Vector3d& F_r_FP) {
  const NodeState f = frameState(model, data, frame);
  const Eigen::Vector3d I_r_FP = f.R_IN * F_r_FP;
  const Eigen::Vector3d wxr = f.I_omega_IN.cross(I_r_FP);
  return {f.I_r_ON + I_r_FP, f.I_v_N + wxr,
          f.I_a_N + f.I_alpha_IN.cross(I_r_FP) + f.I_omega_IN.cross(wxr)};
}

PointState pointState(const Model& model, const Data& data, int point) {
  const Point& p = model.points[point];
  return pointState(model, data, p.frame, p.position);
}

}  // namespace kinviz
