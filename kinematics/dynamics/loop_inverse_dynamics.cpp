#include "kinematics/dynamics/loop_inverse_dynamics.hpp"

#include <Eigen/LU>
#include <limits>
#include <numeric>

#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/loop_dynamics.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz {

namespace {

std::vector<int> allCoordinates(const Model& model) {
  std::vector<int> out(model.coordinates.size());
  std::iota(out.begin(), out.end(), 0);
  return out;
}

Eigen::MatrixXd columns(const Eigen::MatrixXd& A, const std::vector<int>& cols) {
  Eigen::MatrixXd out(A.rows(), Eigen::Index(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) out.col(Eigen::Index(k)) = A.col(cols[k]);
  return out;
}

}  // namespace

std::vector<int> independentCoordinates(const Model& model) {
  std::vector<int> out;
  for (std::size_t i = 0; i < model.coordinates.size(); ++i)
    if (model.coordinates[i].kind != MotionKind::Solved) out.push_back(int(i));
  return out;
}

bool loopVelocityMap(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                     Eigen::MatrixXd& G, Eigen::VectorXd& c) {
  const std::vector<int> u = independentCoordinates(model);
  std::vector<int> v;
  for (std::size_t i = 0; i < model.coordinates.size(); ++i)
    if (model.coordinates[i].kind == MotionKind::Solved) v.push_back(int(i));
  const auto n = Eigen::Index(model.coordinates.size());
  LoopDynamics loops(model, allCoordinates(model));
  loops.evaluate(q, qd, Eigen::VectorXd::Zero(n));  // gamma = Jdot qd
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(columns(loops.J, v));
  G = Eigen::MatrixXd::Zero(n, Eigen::Index(u.size()));
  c = Eigen::VectorXd::Zero(n);
  if (!v.empty() && !lu.isInvertible()) return false;
  for (std::size_t k = 0; k < u.size(); ++k) G(u[k], Eigen::Index(k)) = 1.0;
  if (v.empty()) return true;
  const Eigen::MatrixXd Gv = -lu.solve(columns(loops.J, u));
  const Eigen::VectorXd cv = -lu.solve(loops.gamma);
  for (std::size_t k = 0; k < v.size(); ++k) {
    G.row(v[k]) = Gv.row(Eigen::Index(k));
    c(v[k]) = cv(Eigen::Index(k));
  }
  return true;
}

LoopInverseDynamics loopInverseDynamics(const Model& model, const Data& data, DynamicsData& dd) {
  LoopInverseDynamics out;
  out.independent = independentCoordinates(model);
  for (std::size_t i = 0; i < model.coordinates.size(); ++i)
    if (model.coordinates[i].kind == MotionKind::Solved) out.dependent.push_back(int(i));
  const auto n = Eigen::Index(model.coordinates.size());
  const auto nu = Eigen::Index(out.independent.size());
  const auto eq = Eigen::Index(model.loopEquationCount());
  Eigen::VectorXd q(n), qd(n), qdd(n), D(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    q(i) = data.q[std::size_t(i)].v;
    qd(i) = data.q[std::size_t(i)].d;
    qdd(i) = data.q[std::size_t(i)].dd;
    D(i) = model.coordinates[std::size_t(i)].damping;
  }
  for (const LoopConstraint& loop : model.loops)
    out.I_r_a.push_back(pointState(model, data, loop.frame_a, loop.a).I_r_OP);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto fail = [&] {
    out.singular = true;
    out.G = Eigen::MatrixXd::Constant(n, nu, nan);
    out.c = Eigen::VectorXd::Constant(n, nan);
    out.M = Eigen::MatrixXd::Constant(nu, nu, nan);
    out.bias = out.tau = Eigen::VectorXd::Constant(nu, nan);
    out.lambda = Eigen::VectorXd::Constant(eq, nan);
    out.I_F_a.assign(model.loops.size(), Eigen::Vector3d::Constant(nan));
    return out;
  };
  if (!loopVelocityMap(model, q, qd, out.G, out.c)) return fail();

  // The KKT system of the solved coordinates, the independent accelerations known.
  const std::vector<int>& v = out.dependent;
  Eigen::VectorXd qdd_u = qdd;
  for (const int k : v) qdd_u(k) = 0.0;
  LoopDynamics loops(model, v);
  loops.evaluate(q, qd, qdd_u);  // gamma = Jdot qd + J_u qdd_u, J = J_v
  const Eigen::VectorXd h = rnea(model, dd, q, qd, qdd_u);
  const Eigen::MatrixXd M = crba(model, dd, q);
  const auto nv = Eigen::Index(v.size());
  Eigen::MatrixXd M_vv(nv, nv);
  Eigen::VectorXd rhs(nv);
  for (Eigen::Index a = 0; a < nv; ++a) {
    rhs(a) = -D(v[a]) * qd(v[a]) - h(v[a]);
    for (Eigen::Index b = 0; b < nv; ++b) M_vv(a, b) = M(v[a], v[b]);
  }
  try {
    out.lambda = solveKkt(M_vv, loops.J, rhs, loops.gamma).lambda;
  } catch (const std::domain_error&) {
    return fail();
  }
  Eigen::Index row = 0;
  for (const LoopConstraint& loop : model.loops) {
    Eigen::Vector3d F = Eigen::Vector3d::Zero();
    for (const int comp : loop.components) F(comp) = -out.lambda(row++);
    out.I_F_a.push_back(F);
  }

  out.M = out.G.transpose() * M * out.G;
  out.bias = out.G.transpose() * rnea(model, dd, q, qd, out.c);
  out.tau = out.G.transpose() * (rnea(model, dd, q, qd, qdd) + D.cwiseProduct(qd));
  return out;
}

}  // namespace kinviz
