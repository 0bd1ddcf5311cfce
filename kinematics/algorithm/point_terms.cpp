#include "kinematics/algorithm/point_terms.hpp"

#include <vector>

#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz {

namespace {

// The nodes from `node` up to the root.
std::vector<int> chainTo(const Model& model, int node) {
  std::vector<int> out;
  for (; node >= 0; node = model.nodes[std::size_t(node)].parent) out.push_back(node);
  return out;
}

// The coordinates of the moving nodes from the root to `node`.
std::vector<bool> chainCoordinates(const Model& model, int node) {
  std::vector<bool> out(model.coordinates.size(), false);
  for (const int n : chainTo(model, node)) {
    const Node& nd = model.nodes[std::size_t(n)];
    if (nd.coordinate >= 0 && nd.joint != AxisJoint::Fixed) out[std::size_t(nd.coordinate)] = true;
  }
  return out;
}

}  // namespace

bool relativeMotionComputable(const Model& model, int base_frame, int frame) {
  const int a = model.frames[std::size_t(base_frame)].node;
  if (a < 0) return true;  // I: the relative motion is the motion
  const std::vector<int> chain = chainTo(model, model.frames[std::size_t(frame)].node);
  bool on_chain = false;
  for (const int n : chain) on_chain = on_chain || n == a;
  if (!on_chain) return false;
  const std::vector<bool> held = chainCoordinates(model, a);
  const std::vector<int> a_chain = chainTo(model, a);
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const Node& nd = model.nodes[n];
    if (nd.coordinate < 0 || nd.joint == AxisJoint::Fixed || !held[std::size_t(nd.coordinate)])
      continue;
    bool in_a_chain = false;
    for (const int k : a_chain) in_a_chain = in_a_chain || k == int(n);
    if (!in_a_chain) return false;
  }
  return true;
}

PointTerms pointTerms(const Model& model, const Data& data, const TermsBase& base, int point) {
  const Point& q = model.points[std::size_t(point)];
  const PointState Q = pointState(model, data, point);
  const PointState B = pointState(model, data, base.frame, base.A_r_AB);
  const NodeState A = frameState(model, data, base.frame);
  PointTerms t;
  t.r = Q.I_r_OP - B.I_r_OP;
  t.omega = A.I_omega_IN;
  t.alpha = A.I_alpha_IN;
  t.v = Q.I_v_P;
  t.a = Q.I_a_P;
  t.v_base = B.I_v_P;
  t.a_base = B.I_a_P;
  t.omega_x_r = t.omega.cross(t.r);
  t.alpha_x_r = t.alpha.cross(t.r);
  t.centripetal = t.omega.cross(t.omega_x_r);
  if (base.frame == q.frame) {
    // Fixed to A: nothing relative.
  } else if (relativeMotionComputable(model, base.frame, q.frame)) {
    Data held = data;
    const std::vector<bool> hold =
        chainCoordinates(model, model.frames[std::size_t(base.frame)].node);
    for (std::size_t c = 0; c < hold.size(); ++c) {
      if (!hold[c]) continue;
      held.q[c].d = 0.0;
      held.q[c].dd = 0.0;
    }
    forwardKinematics(model, held);
    const PointState rel = pointState(model, held, point);
    t.v_rel = rel.I_v_P;
    t.a_rel = rel.I_a_P;
  } else {
    t.relative_computed = false;
    t.v_rel = t.v - t.v_base - t.omega_x_r;
    t.a_rel = t.a - t.a_base - t.alpha_x_r - t.centripetal - 2.0 * t.omega.cross(t.v_rel);
  }
  t.coriolis = 2.0 * t.omega.cross(t.v_rel);
  return t;
}

}  // namespace kinviz
