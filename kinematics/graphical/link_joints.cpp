#include "kinematics/graphical/link_joints.hpp"

#include <cmath>

namespace kinviz {

namespace {

constexpr double kPlanarTolerance = 1e-12;

bool keepsZ(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d z = R.col(2);
  return std::abs(z.x()) <= kPlanarTolerance && std::abs(z.y()) <= kPlanarTolerance;
}

/// The frame whose node is `node`, or -1.
int frameOfNode(const Model& model, int node) {
  if (node < 0) return 0;
  for (std::size_t f = 1; f < model.frames.size(); ++f)
    if (model.frames[f].node == node) return int(f);
  return -1;
}

/// The placement of frame f's joint on its parent frame P: the nodes from P's node down to f's
/// node, all fixed but f's own (its joint, acting after its placement), composed into
/// (R_PJ, P_r_PJ), the joint's frame before its motion. False when another node moves (a
/// joint of several axes).
bool jointPlacement(const Model& model, const Frame& f, Eigen::Matrix3d& R_PJ,
                    Eigen::Vector3d& P_r_PJ) {
  const int parent_node = f.parent_frame > 0 ? model.frames[std::size_t(f.parent_frame)].node : -1;
  R_PJ.setIdentity();
  P_r_PJ.setZero();
  for (int k = f.node; k != parent_node; k = model.nodes[std::size_t(k)].parent) {
    if (k < 0) return false;
    const Node& n = model.nodes[std::size_t(k)];
    if (k != f.node && n.joint != AxisJoint::Fixed) return false;
    // J on n's parent N': R_N'J = R_placement R_NJ, N'_r = r_placement + R_placement N_r.
    P_r_PJ = n.R_placement * P_r_PJ + n.r_placement;
    R_PJ = n.R_placement * R_PJ;
  }
  return true;
}

}  // namespace

LinkPlacement linkOf(const Model& model, int frame) {
  LinkPlacement p;
  p.root = frame;
  while (p.root > 0) {
    const Frame& f = model.frames[std::size_t(p.root)];
    Eigen::Matrix3d R_PF;
    Eigen::Vector3d P_r_PF;
    if (f.joint_type != JointType::Fixed || !jointPlacement(model, f, R_PF, P_r_PF)) break;
    p.L_r_LF = R_PF * p.L_r_LF + P_r_PF;
    p.R_LF = R_PF * p.R_LF;
    p.root = f.parent_frame > 0 ? f.parent_frame : 0;
  }
  return p;
}

std::vector<LinkJoint> linkJoints(const Model& model) {
  std::vector<LinkJoint> out;
  for (std::size_t i = 1; i < model.frames.size(); ++i) {
    const Frame& f = model.frames[i];
    const bool one_axis =
        f.joint_type == JointType::Revolute || f.joint_type == JointType::Prismatic;
    Eigen::Matrix3d R_PJ;
    Eigen::Vector3d P_r_PJ;
    if (one_axis && !jointPlacement(model, f, R_PJ, P_r_PJ)) continue;
    const int parent = f.parent_frame > 0 ? f.parent_frame : 0;
    const LinkPlacement pa = linkOf(model, parent);
    LinkJoint j;
    j.a = pa.root;
    j.b = int(i);
    j.frame = int(i);
    if (f.joint_type == JointType::Revolute) {
      j.kind = LinkJoint::Kind::Pin;
      j.L_r_a = pa.R_LF * P_r_PJ + pa.L_r_LF;  // the pivot is the frame's origin
      j.L_r_b = Eigen::Vector3d::Zero();
    } else if (f.joint_type == JointType::Prismatic) {
      j.kind = LinkJoint::Kind::Slider;
      j.a_axis = (pa.R_LF * R_PJ * model.nodes[std::size_t(f.node)].axis).normalized();
    } else if (f.joint_type == JointType::Rolling || f.joint_type == JointType::RollingOnCircle) {
      j.kind = LinkJoint::Kind::Rolling;
    } else {
      continue;
    }
    out.push_back(j);
  }
  for (std::size_t k = 0; k < model.loops.size(); ++k) {
    const LoopConstraint& c = model.loops[k];
    bool x = false, y = false;
    for (const int comp : c.components) {
      x = x || comp == 0;
      y = y || comp == 1;
    }
    if (!x || !y) continue;
    const LinkPlacement la = linkOf(model, c.frame_a), lb = linkOf(model, c.frame_b);
    LinkJoint j;
    j.kind = LinkJoint::Kind::Pin;
    j.a = la.root;
    j.b = lb.root;
    j.L_r_a = la.R_LF * c.a + la.L_r_LF;
    j.L_r_b = lb.R_LF * c.b + lb.L_r_LF;
    j.loop = int(k);
    out.push_back(j);
  }
  return out;
}

std::optional<int> firstSpatialFrame(const Model& model) {
  for (const QuadrotorSpec& q : model.quadrotors) {
    const int f = model.frameIndex(q.frame_name);
    return f >= 0 ? f : 0;
  }
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const Node& n = model.nodes[i];
    bool planar = keepsZ(n.R_placement);
    if (n.joint == AxisJoint::Revolute)
      planar = planar && std::abs(n.axis.x()) <= kPlanarTolerance &&
               std::abs(n.axis.y()) <= kPlanarTolerance;
    if (n.joint == AxisJoint::Prismatic)
      planar = planar && std::abs(n.axis.z()) <= kPlanarTolerance;
    if (planar) continue;
    // The frame the node carries, or the first frame below a hidden intermediate node.
    for (int k = int(i); k < int(model.nodes.size()); ++k) {
      const int f = frameOfNode(model, k);
      if (f > 0 && model.frames[std::size_t(f)].joint_type != JointType::Intermediate) return f;
    }
    return 0;
  }
  return std::nullopt;
}

bool pointOnLink(const Model& model, int point, int frame) {
  const Point& p = model.points[std::size_t(point)];
  const LinkPlacement lp = linkOf(model, p.frame);
  const int link = linkOf(model, frame).root;
  if (lp.root == link) return true;
  if (p.located_on >= 0) return false;  // a rolling contact moves over its link: on it alone
  const Eigen::Vector3d L_r_P = lp.R_LF * p.position + lp.L_r_LF;
  for (const LinkJoint& j : linkJoints(model)) {
    if (j.kind != LinkJoint::Kind::Pin) continue;
    const bool ab = j.a == lp.root && j.b == link, ba = j.b == lp.root && j.a == link;
    if (!ab && !ba) continue;
    const Eigen::Vector3d& pin = ab ? j.L_r_a : j.L_r_b;
    // Both the pin and P are fixed to the point's link: they coincide in its plane or never.
    if ((L_r_P - pin).head<2>().norm() <= 1e-9 * (1.0 + pin.norm())) return true;
  }
  return false;
}

}  // namespace kinviz
