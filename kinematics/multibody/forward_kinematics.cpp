#include "kinematics/multibody/forward_kinematics.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace kinviz {

namespace {

// R <- R * (rotation by q about a unit axis), in place. About a coordinate axis only two
// columns of R change (R Rz(q) = [c r0 + s r1, c r1 - s r0, r2]); other axes use Rodrigues.
void rotateAbout(Eigen::Matrix3d& R, const Eigen::Vector3d& axis, double q) {
  const double c = std::cos(q), s = std::sin(q);
  const auto turn = [&](int i, int j) {
    const Eigen::Vector3d ri = R.col(i), rj = R.col(j);
    R.col(i) = c * ri + s * rj;
    R.col(j) = c * rj - s * ri;
  };
  if (axis == Eigen::Vector3d::UnitZ()) {
    turn(0, 1);
  } else if (axis == Eigen::Vector3d::UnitX()) {
    turn(1, 2);
  } else if (axis == Eigen::Vector3d::UnitY()) {
    turn(2, 0);
  } else {
    R = R * Eigen::AngleAxisd(q, axis).toRotationMatrix();
  }
}

// R * axis, a column of R for a coordinate axis.
Eigen::Vector3d rotate(const Eigen::Matrix3d& R, const Eigen::Vector3d& axis) {
  if (axis == Eigen::Vector3d::UnitZ()) return R.col(2);
  if (axis == Eigen::Vector3d::UnitX()) return R.col(0);
  if (axis == Eigen::Vector3d::UnitY()) return R.col(1);
  return R * axis;
}

bool isIdentity(const Eigen::Matrix3d& R) {
  return R(0, 0) == 1.0 && R(1, 1) == 1.0 && R(2, 2) == 1.0 && R(0, 1) == 0.0 && R(0, 2) == 0.0 &&
         R(1, 0) == 0.0 && R(1, 2) == 0.0 && R(2, 0) == 0.0 && R(2, 1) == 0.0;
}

}  // namespace

// Each node in two parts, written straight into its state: the placement on the parent
// (skipped when it is the identity or zero, as on most joint nodes), then the joint. Revolute
// joints turn N about its own origin, so they change only R_IN, omega and alpha.
void forwardKinematics(const Model& model, Data& data) {
  static const NodeState kInertial{};
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const Node& n = model.nodes[i];
    const NodeState& p = n.parent >= 0 ? data.nodes[n.parent] : kInertial;
    NodeState& s = data.nodes[i];
    // R_IN0 = R_IP R_PN0.
    if (isIdentity(n.R_placement)) {
      s.R_IN = p.R_IN;
    } else {
      s.R_IN.noalias() = p.R_IN * n.R_placement;
    }
    s.I_omega_IN = p.I_omega_IN;
    s.I_alpha_IN = p.I_alpha_IN;
    const bool offset =
        !(n.r_placement.x() == 0.0 && n.r_placement.y() == 0.0 && n.r_placement.z() == 0.0);
    const Jet q = n.coordinate >= 0 ? data.q[n.coordinate] : Jet{};
    if (n.joint == AxisJoint::Prismatic) {
      // I_r = R_IP P_r_PN0 + R_IN0 axis q from the parent's origin to the node's; the slide
      // adds its relative velocity and acceleration and the Coriolis term 2 omega x v_rel.
      const Eigen::Vector3d I_axis = rotate(s.R_IN, n.axis);
      Eigen::Vector3d I_r = I_axis * q.v;
      if (offset) I_r.noalias() += p.R_IN * n.r_placement;
      const Eigen::Vector3d I_v_rel = I_axis * q.d;
      const Eigen::Vector3d wxr = p.I_omega_IN.cross(I_r);
      s.I_r_ON = p.I_r_ON + I_r;
      s.I_v_N = p.I_v_N + wxr + I_v_rel;
      s.I_a_N = p.I_a_N + p.I_alpha_IN.cross(I_r) + p.I_omega_IN.cross(wxr) +
                2.0 * p.I_omega_IN.cross(I_v_rel) + I_axis * q.dd;
      continue;
    }
    if (offset) {
      const Eigen::Vector3d I_r = p.R_IN * n.r_placement;
      const Eigen::Vector3d wxr = p.I_omega_IN.cross(I_r);
      s.I_r_ON = p.I_r_ON + I_r;
      s.I_v_N = p.I_v_N + wxr;
      s.I_a_N = p.I_a_N + p.I_alpha_IN.cross(I_r) + p.I_omega_IN.cross(wxr);
    } else {
      s.I_r_ON = p.I_r_ON;
      s.I_v_N = p.I_v_N;
      s.I_a_N = p.I_a_N;
    }
    if (n.joint == AxisJoint::Revolute) {
      const Eigen::Vector3d I_axis = rotate(s.R_IN, n.axis);
      rotateAbout(s.R_IN, n.axis, q.v);
      const Eigen::Vector3d w_rel = I_axis * q.d;
      s.I_omega_IN += w_rel;
      s.I_alpha_IN += I_axis * q.dd + p.I_omega_IN.cross(w_rel);
    }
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

Eigen::Vector3d pointInFrame(const Model& model, const Data& data, int point) {
  const Point& p = model.points[std::size_t(point)];
  if (p.located_on < 0) return p.position;
  const NodeState& at = data.nodes[std::size_t(p.located_on)];
  const NodeState f = frameState(model, data, p.frame);
  return f.R_IN.transpose() * (at.I_r_ON + at.R_IN * p.position - f.I_r_ON);
}

PointState pointState(const Model& model, const Data& data, int point) {
  const Point& p = model.points[std::size_t(point)];
  return pointState(model, data, p.frame, pointInFrame(model, data, point));
}

}  // namespace kinviz
