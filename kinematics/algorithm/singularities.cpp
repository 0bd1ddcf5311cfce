#include "kinematics/algorithm/singularities.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "kinematics/multibody/constraint_jacobian.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/multibody/jacobians.hpp"

namespace kinviz {

namespace {

// The nodes from the root to `node`.
std::vector<int> chainTo(const Model& model, int node) {
  std::vector<int> out;
  for (; node >= 0; node = model.nodes[std::size_t(node)].parent) out.push_back(node);
  return out;
}

RankFlag rankFlag(const Eigen::MatrixXd& J) {
  RankFlag f;
  if (J.size() == 0) return f;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const Eigen::Index last = s.size() - 1;
  f.sigma_max = s(0);
  f.sigma_min = s(last);
  f.near = !(f.sigma_min >= kRankRatio * f.sigma_max) || f.sigma_max == 0.0;
  f.singular = !(f.sigma_min > kRoundOffRankRatio * f.sigma_max) || f.sigma_max == 0.0;
  const auto signed_unit = [](Eigen::VectorXd v) {
    Eigen::Index k = 0;
    v.cwiseAbs().maxCoeff(&k);
    return v(k) < 0 ? Eigen::VectorXd(-v) : v;
  };
  f.left = signed_unit(svd.matrixU().col(last));
  f.right = signed_unit(svd.matrixV().col(last));
  return f;
}

}  // namespace

SingularityChecks singularityChecks(const Model& model, bool planar) {
  SingularityChecks out;
  out.planar = planar;
  for (std::size_t f = 1; f < model.frames.size(); ++f) {
    const Frame& fr = model.frames[f];
    if (fr.joint_type != JointType::Spherical && fr.joint_type != JointType::Free) continue;
    SingularityChecks::Gimbal g;
    g.frame = int(f);
    int node = fr.node;
    bool ok = true;
    for (int k = 2; k >= 0; --k) {
      ok = ok && node >= 0 && model.nodes[std::size_t(node)].joint == AxisJoint::Revolute &&
           model.nodes[std::size_t(node)].coordinate >= 0;
      if (!ok) break;
      g.nodes[std::size_t(k)] = node;
      node = model.nodes[std::size_t(node)].parent;
    }
    if (ok) out.gimbals.push_back(g);
  }
  // Independent coordinates that structurally move each coordinate: itself, a link's source,
  // and for a Solved coordinate every independent coordinate on the chains of the loops.
  const std::size_t n = model.coordinates.size();
  std::vector<std::vector<bool>> moves(n, std::vector<bool>(n, false));
  for (std::size_t c = 0; c < n; ++c)
    if (isIndependentCoordinate(model, int(c))) moves[c][c] = true;
  std::vector<bool> loop_moves(n, false);
  for (const LoopConstraint& loop : model.loops) {
    for (const int frame : {loop.frame_a, loop.frame_b}) {
      for (const int node : chainTo(model, model.frames[std::size_t(frame)].node)) {
        const int c = model.nodes[std::size_t(node)].coordinate;
        if (c >= 0 && isIndependentCoordinate(model, c)) loop_moves[std::size_t(c)] = true;
      }
    }
  }
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t c = 0; c < n; ++c) {
      const Coordinate& k = model.coordinates[c];
      if (k.kind == MotionKind::Solved) moves[c] = loop_moves;
      if (k.kind == MotionKind::Linked && k.link.coordinate >= 0)
        moves[c] = moves[std::size_t(k.link.coordinate)];
    }
  }
  const int dims = planar ? 2 : 3;
  for (std::size_t p = 0; p < model.points.size(); ++p) {
    std::vector<bool> any(n, false);
    const int frame = model.points[p].frame;
    if (frame <= 0) continue;
    bool on_base = false;
    for (const int node : chainTo(model, model.frames[std::size_t(frame)].node)) {
      const int c = model.nodes[std::size_t(node)].coordinate;
      if (c < 0 || model.nodes[std::size_t(node)].joint == AxisJoint::Fixed) continue;
      on_base = on_base || model.coordinates[std::size_t(c)].link.base >= 0;
      for (std::size_t k = 0; k < n; ++k) any[k] = any[k] || moves[std::size_t(c)][k];
    }
    // A mobile base's pose is not free: its inputs and its nonholonomic constraint say how it
    // moves (kinematics/bases/base_input_map.hpp), not a Jacobian in pose coordinates.
    if (!on_base && std::count(any.begin(), any.end(), true) >= dims)
      out.arm_points.push_back(int(p));
  }
  out.loops = model.solvedCount() > 0 && model.loopEquationCount() > 0;
  return out;
}

Singularities evaluateSingularities(const Model& model, const Data& data,
                                    const SingularityChecks& checks,
                                    const IndependentRates& rates) {
  Singularities out;
  for (const SingularityChecks::Gimbal& g : checks.gimbals) {
    Eigen::Matrix3d axes;
    for (int k = 0; k < 3; ++k) {
      const Node& node = model.nodes[std::size_t(g.nodes[std::size_t(k)])];
      const Eigen::Matrix3d R_parent = node.parent >= 0 ? data.nodes[std::size_t(node.parent)].R_IN
                                                        : Eigen::Matrix3d::Identity();
      axes.col(k) = R_parent * node.R_placement * node.axis;
    }
    GimbalFlag f;
    f.middle_angle = data.q[std::size_t(model.nodes[std::size_t(g.nodes[1])].coordinate)].v;
    f.distance = std::asin(std::min(1.0, std::abs(axes.determinant())));
    f.near = !(f.distance >= kGimbalLockDistance);
    out.gimbals.push_back(f);
  }
  const Eigen::Index rows = checks.planar ? 2 : 3;
  for (const int p : checks.arm_points) {
    const Eigen::MatrixXd J = pointJacobian(model, data, model.points[std::size_t(p)].frame,
                                            pointInFrame(model, data, p)) *
                              rates.S;
    out.arms.push_back(rankFlag(J.topRows(rows)));
  }
  if (checks.loops) {
    const Eigen::MatrixXd Jc = constraintJacobian(model, data);
    std::vector<Eigen::Index> solved;
    for (std::size_t c = 0; c < model.coordinates.size(); ++c)
      if (model.coordinates[c].kind == MotionKind::Solved) solved.push_back(Eigen::Index(c));
    Eigen::MatrixXd Js(Jc.rows(), Eigen::Index(solved.size()));
    for (std::size_t k = 0; k < solved.size(); ++k) Js.col(Eigen::Index(k)) = Jc.col(solved[k]);
    out.loops = rankFlag(Js);
  }
  return out;
}

}  // namespace kinviz
