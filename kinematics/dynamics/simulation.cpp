#include "kinematics/dynamics/simulation.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "kinematics/dynamics/aba.hpp"
#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/dynamics/fixed_step.hpp"
#include "kinematics/dynamics/force_law.hpp"
#include "kinematics/dynamics/loop_dynamics.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/scene_error.hpp"

namespace kinviz {

namespace {

// The equations of motion of the simulated coordinates at one time.
class Dynamics {
 public:
  // With loops, the Solved coordinates move with the dynamics too (under the constraints).
  explicit Dynamics(const Model& model) : m_(model), data_(model), law_(model) {
    for (std::size_t i = 0; i < model.coordinates.size(); ++i) {
      const MotionKind kind = model.coordinates[i].kind;
      if (kind == MotionKind::Simulated || kind == MotionKind::Solved) free_.push_back(int(i));
    }
    const auto n = Eigen::Index(model.coordinates.size());
    q_ = qd_ = qdd_ = tau_ = Eigen::VectorXd::Zero(n);
    if (!model.loops.empty()) loops_.emplace(model, free_);
  }

  Eigen::Index size() const { return Eigen::Index(free_.size()); }
  const std::vector<int>& simulated() const { return free_; }

  // qdd of the simulated coordinates at time s and their state (qs, qds).
  Eigen::VectorXd accelerations(double s, const Eigen::VectorXd& qs, const Eigen::VectorXd& qds) {
    setState(s, qs, qds);
    law_.set(q_, qd_, qdd_);  // force laws read the whole state of this stage
    for (Eigen::Index f = 0; f < size(); ++f) {
      const Coordinate& c = m_.coordinates[free_[f]];
      tau_(free_[f]) = (c.force ? law_.force(*c.force, s) : 0.0) - c.damping * qds(f);
    }
    if (loops_) return constrained();
    Eigen::VectorXd out(size());
    if (size() == Eigen::Index(m_.coordinates.size())) {
      const Eigen::VectorXd& qdd = aba(m_, data_, q_, qd_, tau_);
      for (Eigen::Index f = 0; f < size(); ++f) out(f) = qdd(free_[f]);
      return out;
    }
    const Eigen::VectorXd& bias = rnea(m_, data_, q_, qd_, qdd_);
    Eigen::VectorXd rhs(size());
    for (Eigen::Index f = 0; f < size(); ++f) rhs(f) = tau_(free_[f]) - bias(free_[f]);
    const Eigen::MatrixXd& M = crba(m_, data_, q_);
    Eigen::MatrixXd Mss(size(), size());
    for (Eigen::Index a = 0; a < size(); ++a)
      for (Eigen::Index b = 0; b < size(); ++b) Mss(a, b) = M(free_[a], free_[b]);
    return Mss.ldlt().solve(rhs);
  }

  // The start state (q, qd) of the simulated coordinates from their initial values and rates;
  // with loops, the solved coordinates assembled and moving with them.
  void initialState(Eigen::VectorXd& q, Eigen::VectorXd& qd) {
    for (Eigen::Index f = 0; f < size(); ++f) {
      const Coordinate& c = m_.coordinates[free_[f]];
      q(f) = c.value;
      qd(f) = c.kind == MotionKind::Simulated ? c.rate : 0.0;
    }
    if (!loops_) return;
    accelerations(m_.start_time, q, qd);  // the prescribed coordinates at the start
    loops_->assemble(m_.start_time, q_, qd_);
    for (Eigen::Index f = 0; f < size(); ++f) {
      q(f) = q_(free_[f]);
      qd(f) = qd_(free_[f]);
    }
  }

  // One step of h (negative: backwards) from time s, then back onto the loop constraints.
  void step(double s, double h, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
    integrate(s, h, q, qd);
    if (!loops_) return;
    // The projection needs the full state and M_ff at the new state, not its accelerations.
    setState(s + h, q, qd);
    massMatrix();
    loops_->project(s + h, q_, qd_, Mff_);
    for (Eigen::Index f = 0; f < size(); ++f) {
      q(f) = q_(free_[f]);
      qd(f) = qd_(free_[f]);
    }
  }

 private:
  // The full state at time s: the prescribed coordinates from their motions, the simulated
  // ones (qs, qds) with zero accelerations (the bias of the equations of motion).
  void setState(double s, const Eigen::VectorXd& qs, const Eigen::VectorXd& qds) {
    for (std::size_t i = 0; i < m_.coordinates.size(); ++i) {
      const Coordinate& c = m_.coordinates[i];
      const auto k = Eigen::Index(i);
      Jet j = Jet::constant(c.value);
      if (c.kind == MotionKind::Expression) j = c.expression->evaluate(s);
      if (c.kind == MotionKind::Keyframes) j = c.keyframes->evaluate(s);
      q_(k) = j.v;
      qd_(k) = j.d;
      qdd_(k) = j.dd;
      tau_(k) = 0.0;
    }
    for (Eigen::Index f = 0; f < size(); ++f) {
      const int k = free_[f];
      q_(k) = qs(f);
      qd_(k) = qds(f);
      qdd_(k) = 0.0;
    }
  }

  // Mff_: the mass matrix of the dynamic coordinates at q_.
  void massMatrix() {
    const Eigen::MatrixXd& M = crba(m_, data_, q_);
    Mff_.resize(size(), size());
    for (Eigen::Index a = 0; a < size(); ++a)
      for (Eigen::Index b = 0; b < size(); ++b) Mff_(a, b) = M(free_[a], free_[b]);
  }

  // KKT accelerations at the state in q_, qd_ (qdd_ of the dynamic coordinates zero).
  Eigen::VectorXd constrained() {
    const Eigen::VectorXd& bias = rnea(m_, data_, q_, qd_, qdd_);
    Eigen::VectorXd rhs(size());
    for (Eigen::Index f = 0; f < size(); ++f) rhs(f) = tau_(free_[f]) - bias(free_[f]);
    massMatrix();
    loops_->evaluate(q_, qd_, qdd_);
    return loops_->accelerations(Mff_, rhs);
  }

  void integrate(double s, double h, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
    const auto a = [this](double time, const Eigen::VectorXd& qs, const Eigen::VectorXd& qds) {
      return accelerations(time, qs, qds);
    };
    if (m_.integrator == Integrator::SemiImplicitEuler)
      semiImplicitEulerStep(a, s, q, qd, h);
    else
      rk4StepSecondOrder(a, s, q, qd, h);
  }

  const Model& m_;
  DynamicsData data_;
  ForceLawState law_;
  std::vector<int> free_;
  Eigen::VectorXd q_, qd_, qdd_, tau_;
  Eigen::MatrixXd Mff_;  // with loops: M of the dynamic coordinates at q_ (last KKT solve)
  std::optional<LoopDynamics> loops_;
};

// Integrates the simulated coordinates from the start (or the cached grid state) to t and writes
// them into data.q. Throws std::domain_error on a singular system.
void integrateTo(const Model& model, Data& data, double t, Dynamics& dyn, long goal, long dir) {
  const double h = model.simulation_step, t0 = model.start_time;
  Eigen::VectorXd q(dyn.size()), qd(dyn.size());
  long k = 0;
  Data::SimulationCache& cache = data.simulation;
  const auto n = std::size_t(dyn.size());
  if (cache.q.size() != dyn.size()) cache = {};  // another model's state
  // The latest kept state at or before the goal: a checkpoint, or the cached step if later.
  const long kept = long(cache.checkpoints.size() / (2 * n));
  const long checkpoint = dir > 0 ? std::min(goal / kSimulationCheckpointSteps, kept - 1) : -1;
  if (dir > 0 && cache.step >= 0 && cache.step <= goal &&
      cache.step >= checkpoint * kSimulationCheckpointSteps) {
    k = cache.step;
    q = cache.q;
    qd = cache.qd;
  } else if (checkpoint >= 0) {
    k = checkpoint * kSimulationCheckpointSteps;
    const double* state = cache.checkpoints.data() + 2 * n * std::size_t(checkpoint);
    q = Eigen::Map<const Eigen::VectorXd>(state, dyn.size());
    qd = Eigen::Map<const Eigen::VectorXd>(state + n, dyn.size());
  } else {
    dyn.initialState(q, qd);
  }
  // Keeps the state of step k when it is the next checkpoint (forwards only).
  const auto keep = [&] {
    if (dir < 0 || k % kSimulationCheckpointSteps != 0 ||
        k / kSimulationCheckpointSteps != long(cache.checkpoints.size() / (2 * n)))
      return;
    cache.checkpoints.insert(cache.checkpoints.end(), q.data(), q.data() + n);
    cache.checkpoints.insert(cache.checkpoints.end(), qd.data(), qd.data() + n);
  };
  keep();
  while (k != goal) {
    dyn.step(t0 + double(k) * h, double(dir) * h, q, qd);
    k += dir;
    keep();
  }
  if (dir > 0) {
    cache.step = k;
    cache.q = q;
    cache.qd = qd;
  }
  const double rest = t - (t0 + double(k) * h);
  if (rest != 0.0) dyn.step(t0 + double(k) * h, rest, q, qd);
  const Eigen::VectorXd qdd = dyn.accelerations(t, q, qd);
  for (Eigen::Index f = 0; f < dyn.size(); ++f) data.q[dyn.simulated()[f]] = {q(f), qd(f), qdd(f)};
}

}  // namespace

bool hasSimulation(const Model& model) {
  return std::any_of(model.coordinates.begin(), model.coordinates.end(),
                     [](const Coordinate& c) { return c.kind == MotionKind::Simulated; });
}

void simulateCoordinates(const Model& model, Data& data, double t) {
  Dynamics dyn(model);
  const double h = model.simulation_step, t0 = model.start_time;
  const double steps = std::floor((t - t0) / h);
  if (!(std::abs(steps) <= double(kMaxSimulationSteps))) {
    const Coordinate& c = model.coordinates[dyn.simulated().front()];
    std::ostringstream os;
    os << "simulated coordinate '" << c.name << "' cannot be evaluated at t = " << t
       << " s: it is integrated in steps of " << h << " s from the start time " << t0
       << " s, at most " << double(kMaxSimulationSteps) << " steps ("
       << double(kMaxSimulationSteps) * h << " s, see docs/limits.md)";
    throw EvaluationError(model.source, c.where.line, c.where.column, os.str());
  }
  const long target = static_cast<long>(steps);
  const long dir = target >= 0 ? 1 : -1;
  const long goal = target >= 0 ? target : target + 1;  // grid point between start and t
  try {
    integrateTo(model, data, t, dyn, goal, dir);
  } catch (const std::domain_error& e) {
    // A singular mass matrix or KKT system met on the way (a mass so large that the inertias
    // overflow, a loop reaching a dead point): an error of the scene at this time.
    const Coordinate& c = model.coordinates[dyn.simulated().front()];
    std::ostringstream os;
    os << "simulated coordinate '" << c.name << "' cannot be evaluated at t = " << t
       << " s: " << e.what()
       << "; expected masses, inertias and forces that give finite accelerations";
    throw EvaluationError(model.source, c.where.line, c.where.column, os.str());
  }
}

}  // namespace kinviz
