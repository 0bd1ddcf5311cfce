#include "kinematics/multibody/loop_closure.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <sstream>

#include "kinematics/multibody/coordinates.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/multibody/jacobians.hpp"
#include "kinematics/multibody/scene_error.hpp"

namespace kinviz {

namespace {

// sigma_min / sigma_max of the constraint Jacobian below which the loop's rates are not
// defined (docs/eval-json.md: loop_toggle.rates_defined).
constexpr double kRatesDefinedRatio = 1e-5;

std::vector<int> solvedCoordinates(const Model& model) {
  std::vector<int> out;
  for (std::size_t i = 0; i < model.coordinates.size(); ++i)
    if (model.coordinates[i].kind == MotionKind::Solved) out.push_back(int(i));
  return out;
}

// Residual rows of every loop: (p_a - p_b) in the chosen components; `which` selects position
// (0), velocity (1) or acceleration (2) of the two points.
Eigen::VectorXd loopResidual(const Model& model, const Data& data, int which) {
  Eigen::VectorXd g(model.loopEquationCount());
  int row = 0;
  for (const LoopConstraint& loop : model.loops) {
    const PointState a = pointState(model, data, loop.frame_a, loop.a);
    const PointState b = pointState(model, data, loop.frame_b, loop.b);
    const Eigen::Vector3d d = which == 0   ? Eigen::Vector3d(a.I_r_OP - b.I_r_OP)
                              : which == 1 ? Eigen::Vector3d(a.I_v_P - b.I_v_P)
                                           : Eigen::Vector3d(a.I_a_P - b.I_a_P);
    for (int c : loop.components) g(row++) = d(c);
  }
  return g;
}

// d(residual)/d(solved coordinates).
Eigen::MatrixXd loopJacobian(const Model& model, const Data& data, const std::vector<int>& solved) {
  Eigen::MatrixXd J(model.loopEquationCount(), solved.size());
  int row = 0;
  for (const LoopConstraint& loop : model.loops) {
    const Eigen::Matrix3Xd Ja = pointJacobian(model, data, loop.frame_a, loop.a);
    const Eigen::Matrix3Xd Jb = pointJacobian(model, data, loop.frame_b, loop.b);
    for (int c : loop.components) {
      for (std::size_t k = 0; k < solved.size(); ++k)
        J(row, Eigen::Index(k)) = Ja(c, solved[k]) - Jb(c, solved[k]);
      ++row;
    }
  }
  return J;
}

std::string worstLoop(const Model& model, const Eigen::VectorXd& g) {
  int row = 0, best = 0;
  double worst = -1.0;
  for (std::size_t l = 0; l < model.loops.size(); ++l) {
    for (std::size_t c = 0; c < model.loops[l].components.size(); ++c, ++row) {
      if (std::abs(g(row)) > worst) {
        worst = std::abs(g(row));
        best = int(l);
      }
    }
  }
  return model.loops.empty() ? std::string() : model.loops[best].name;
}

// Newton's method on the loop positions at the coordinates already in data.q (driven ones at
// the right time), starting from `guess`. Returns the solution or throws LoopError.
Eigen::VectorXd solveLoops(const Model& model, Data& data, const std::vector<int>& solved,
                           Eigen::VectorXd guess, double t) {
  const double tol = 1e-12;
  for (int it = 0; it < 60; ++it) {
    for (std::size_t k = 0; k < solved.size(); ++k)
      data.q[solved[k]] = Jet::constant(guess(Eigen::Index(k)));
    forwardKinematics(model, data);
    const Eigen::VectorXd g = loopResidual(model, data, 0);
    if (g.lpNorm<Eigen::Infinity>() < tol) return guess;
    const Eigen::MatrixXd J = loopJacobian(model, data, solved);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
    if (qr.rank() < J.cols()) {
      if (g.lpNorm<Eigen::Infinity>() < 1e-9) return guess;
      throw LoopError(worstLoop(model, g), t,
                      "the constraint Jacobian is singular (the mechanism is at a dead point)");
    }
    Eigen::VectorXd step = qr.solve(-g);
    const double big = step.lpNorm<Eigen::Infinity>();
    if (big > 0.5) step *= 0.5 / big;  // damped: stay on the current assembly branch
    guess += step;
  }
  for (std::size_t k = 0; k < solved.size(); ++k)
    data.q[solved[k]] = Jet::constant(guess(Eigen::Index(k)));
  forwardKinematics(model, data);
  const Eigen::VectorXd g = loopResidual(model, data, 0);
  std::ostringstream why;
  why << "cannot close (residual " << g.lpNorm<Eigen::Infinity>()
      << "): the driven coordinates are outside the mechanism's range";
  throw LoopError(worstLoop(model, g), t, why.str());
}

}  // namespace

LoopError::LoopError(const std::string& loop, double time, const std::string& why)
    : std::runtime_error([&] {
        std::ostringstream os;
        os << "loop '" << loop << "' at t = " << time << " s: " << why;
        return os.str();
      }()),
      loop_(loop),
      time_(time) {}

// Positions of the Solved coordinates at time t by continuation along the fixed grid.
void closeLoops(const Model& model, Data& data, double t) {
  const std::vector<int> solved = solvedCoordinates(model);
  if (solved.empty()) return;
  const double h = model.continuation_step, t0 = model.start_time;
  const double steps = std::floor((t - t0) / h);
  if (!(std::abs(steps) <= double(kMaxContinuationSteps))) {
    std::ostringstream os;
    os << "loop '" << model.loops.front().name << "' cannot be closed at t = " << t
       << " s: the loop solver follows the mechanism in steps of " << h << " s from the start time "
       << t0 << " s, at most " << double(kMaxContinuationSteps) << " steps ("
       << double(kMaxContinuationSteps) * h << " s, see docs/limits.md)";
    const SourceLocation& at = model.loops.front().where;
    throw EvaluationError(model.source, at.line, at.column, os.str());
  }
  const long target = static_cast<long>(steps);
  const long dir = target >= 0 ? 1 : -1;
  const long goal = target >= 0 ? target : target + 1;
  Eigen::VectorXd x(solved.size());
  long k = 0;
  if (data.loop_step >= 0 && dir > 0 && data.loop_step <= goal) {
    k = data.loop_step;
    x = data.loop_solution;
  } else {
    for (std::size_t i = 0; i < solved.size(); ++i)
      x(Eigen::Index(i)) = model.coordinates[solved[i]].value;
    evaluateCoordinates(model, data, t0);
    x = solveLoops(model, data, solved, x, t0);
  }
  while (k != goal) {
    k += dir;
    const double tk = t0 + double(k) * h;
    evaluateCoordinates(model, data, tk);
    x = solveLoops(model, data, solved, x, tk);
  }
  if (dir > 0) {
    data.loop_step = k;
    data.loop_solution = x;
  }
  evaluateCoordinates(model, data, t);
  x = solveLoops(model, data, solved, x, t);

  // Rates and accelerations from the constraint Jacobian: J_u qd_u = -(velocity residual with
  // qd_u = 0), then J_u qdd_u = -(acceleration residual with qdd_u = 0).
  const Eigen::MatrixXd J = loopJacobian(model, data, solved);
  // At a toggle the Jacobian is singular and the rates are not defined: the driven coordinate's
  // rate would need an infinite one of the loop (or, at rest there, 0/0 with different limits on
  // either side). The positions are closed to a residual of 1e-12, so at a toggle the computed
  // sigma_min is about 1e-6 sigma_max, and below kRatesDefinedRatio the rates would be numbers
  // made of that roundoff: they are NaN instead (null in `eval --json`, docs/eval-json.md).
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  if (sigma.size() > 0 && !(sigma(sigma.size() - 1) > kRatesDefinedRatio * sigma(0))) {
    for (const int k : solved)
      data.q[k].d = data.q[k].dd = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
  const Eigen::VectorXd qd = qr.solve(-loopResidual(model, data, 1));
  for (std::size_t k2 = 0; k2 < solved.size(); ++k2) data.q[solved[k2]].d = qd(Eigen::Index(k2));
  forwardKinematics(model, data);
  const Eigen::VectorXd qdd = qr.solve(-loopResidual(model, data, 2));
  for (std::size_t k2 = 0; k2 < solved.size(); ++k2) data.q[solved[k2]].dd = qdd(Eigen::Index(k2));
}

}  // namespace kinviz
