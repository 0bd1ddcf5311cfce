#include "kinematics/dynamics/loop_dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <sstream>
#include <stdexcept>

#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/multibody/jacobians.hpp"
#include "kinematics/multibody/loop_closure.hpp"

namespace kinviz {

LoopDynamics::LoopDynamics(const Model& model, std::vector<int> dynamic)
    : model_(model), dynamic_(std::move(dynamic)), data_(model) {
  const int eq = model.loopEquationCount();
  phi = phidot = gamma = Eigen::VectorXd::Zero(eq);
  J = Eigen::MatrixXd::Zero(eq, Eigen::Index(dynamic_.size()));
}

void LoopDynamics::evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& qdd) {
  for (std::size_t i = 0; i < model_.coordinates.size(); ++i) {
    const auto k = Eigen::Index(i);
    data_.q[i] = {q(k), qd(k), qdd(k)};
  }
  forwardKinematics(model_, data_);
  int row = 0;
  for (const LoopConstraint& loop : model_.loops) {
    const PointState a = pointState(model_, data_, loop.frame_a, loop.a);
    const PointState b = pointState(model_, data_, loop.frame_b, loop.b);
    const Eigen::Matrix3Xd Ja = pointJacobian(model_, data_, loop.frame_a, loop.a);
    const Eigen::Matrix3Xd Jb = pointJacobian(model_, data_, loop.frame_b, loop.b);
    for (const int c : loop.components) {
      phi(row) = a.I_r_OP(c) - b.I_r_OP(c);
      phidot(row) = a.I_v_P(c) - b.I_v_P(c);
      gamma(row) = a.I_a_P(c) - b.I_a_P(c);
      for (std::size_t f = 0; f < dynamic_.size(); ++f)
        J(row, Eigen::Index(f)) = Ja(c, dynamic_[f]) - Jb(c, dynamic_[f]);
      ++row;
    }
  }
}

KktSolution solveKkt(const Eigen::MatrixXd& M, const Eigen::MatrixXd& J, const Eigen::VectorXd& rhs,
                     const Eigen::VectorXd& gamma) {
  const Eigen::Index n = M.rows(), m = J.rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = M;
  K.topRightCorner(n, m) = J.transpose();
  K.bottomLeftCorner(m, n) = J;
  Eigen::VectorXd b(n + m);
  b << rhs, -gamma;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
  if (!lu.isInvertible())
    throw std::domain_error(
        "the equations of motion with the loop constraints are singular (a loop at a dead "
        "point, a redundant loop or a coordinate that moves no mass)");
  const Eigen::VectorXd x = lu.solve(b);
  return {x.head(n), x.tail(m)};
}

Eigen::VectorXd LoopDynamics::accelerations(const Eigen::MatrixXd& M_ff,
                                            const Eigen::VectorXd& rhs) {
  KktSolution x = solveKkt(M_ff, J, rhs, gamma);
  lambda = std::move(x.lambda);
  return x.qdd;
}

void LoopDynamics::project(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                           const Eigen::MatrixXd& M_ff) {
  // The M-weighted minimum-norm solution of J dx = -r: dx = -M^-1 J^T (J M^-1 J^T)^-1 r. When
  // M_ff is only semi-definite (a coordinate that moves no mass but is held by the loop), the
  // same correction is the solution of the KKT system [M J^T; J 0] [dx; mu] = [0; -r].
  const Eigen::LLT<Eigen::MatrixXd> llt(M_ff);
  const bool definite = llt.info() == Eigen::Success;
  const auto correction = [&](const Eigen::VectorXd& r) -> Eigen::VectorXd {
    if (definite) {
      const Eigen::MatrixXd Y = llt.solve(J.transpose());
      return -Y * (J * Y).ldlt().solve(r);
    }
    try {
      return solveKkt(M_ff, J, Eigen::VectorXd::Zero(M_ff.rows()), r).qdd;
    } catch (const std::domain_error& e) {
      throw LoopError(model_.loops.front().name, t, e.what());
    }
  };
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  for (int it = 0;; ++it) {
    evaluate(q, qd, zero);
    if (phi.lpNorm<Eigen::Infinity>() <= kTolerance) break;
    if (it == 20) {
      std::ostringstream why;
      why << "the simulated state leaves the constraint (residual " << phi.lpNorm<Eigen::Infinity>()
          << " m) and cannot be projected back";
      throw LoopError(model_.loops.front().name, t, why.str());
    }
    const Eigen::VectorXd dq = correction(phi);
    for (std::size_t f = 0; f < dynamic_.size(); ++f) q(dynamic_[f]) += dq(Eigen::Index(f));
  }
  if (phidot.lpNorm<Eigen::Infinity>() <= kTolerance) return;
  const Eigen::VectorXd dqd = correction(phidot);
  for (std::size_t f = 0; f < dynamic_.size(); ++f) qd(dynamic_[f]) += dqd(Eigen::Index(f));
}

void LoopDynamics::assemble(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  std::vector<Eigen::Index> solved;  // columns of J
  for (std::size_t f = 0; f < dynamic_.size(); ++f)
    if (model_.coordinates[dynamic_[f]].kind == MotionKind::Solved)
      solved.push_back(Eigen::Index(f));
  const auto columns = [&] {
    Eigen::MatrixXd Js(J.rows(), Eigen::Index(solved.size()));
    for (std::size_t k = 0; k < solved.size(); ++k) Js.col(Eigen::Index(k)) = J.col(solved[k]);
    return Js;
  };
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  for (int it = 0;; ++it) {
    evaluate(q, qd, zero);
    if (phi.lpNorm<Eigen::Infinity>() <= kTolerance) break;
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(columns());
    if (it == 60 || qr.rank() < Eigen::Index(solved.size())) {
      std::ostringstream why;
      why << "cannot close at the start (residual " << phi.lpNorm<Eigen::Infinity>()
          << "): the simulated coordinates' initial values are outside the mechanism's range";
      throw LoopError(model_.loops.front().name, t, why.str());
    }
    Eigen::VectorXd step = qr.solve(-phi);
    const double big = step.lpNorm<Eigen::Infinity>();
    if (big > 0.5) step *= 0.5 / big;  // damped: stay on the assembly branch of the guesses
    for (std::size_t k = 0; k < solved.size(); ++k)
      q(dynamic_[std::size_t(solved[k])]) += step(Eigen::Index(k));
  }
  // The solved coordinates' rates from J_s qd_s = -(phidot with qd_s = 0).
  for (const Eigen::Index f : solved) qd(dynamic_[std::size_t(f)]) = 0.0;
  evaluate(q, qd, zero);
  const Eigen::VectorXd rates = columns().colPivHouseholderQr().solve(-phidot);
  for (std::size_t k = 0; k < solved.size(); ++k)
    qd(dynamic_[std::size_t(solved[k])]) = rates(Eigen::Index(k));
}

}  // namespace kinviz
