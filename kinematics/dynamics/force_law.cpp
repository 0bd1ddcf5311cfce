#include "kinematics/dynamics/force_law.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/loop_inverse_dynamics.hpp"
#include "kinematics/dynamics/rnea.hpp"

namespace kinviz {

namespace {

enum Function { kGravity = 0, kBias, kMass, kMassTimes, kComputedTorque };

std::vector<int> simulatedCoordinates(const Model& model) {
  std::vector<int> out;
  for (std::size_t i = 0; i < model.coordinates.size(); ++i)
    if (model.coordinates[i].kind == MotionKind::Simulated) out.push_back(int(i));
  return out;
}

}  // namespace

Expression compileForceLaw(std::string_view text, const Model& model,
                           const ParameterLookup& parameters,
                           const std::vector<std::string>& parameterNames) {
  const std::vector<int> sim = simulatedCoordinates(model);
  std::string list;
  for (const int k : sim) list += (list.empty() ? "" : ", ") + model.coordinates[k].name;
  const int n = int(model.coordinates.size());
  const int ns = int(sim.size());

  ExpressionSymbols symbols;
  symbols.variable = [&model, n](std::string_view name) -> std::optional<int> {
    if (const int i = model.coordinateIndex(name); i >= 0) return i;
    if (name.size() > kRateSuffix.size() && name.ends_with(kRateSuffix)) {
      const int i = model.coordinateIndex(name.substr(0, name.size() - kRateSuffix.size()));
      if (i >= 0) return n + i;
    }
    return std::nullopt;
  };
  // With loops the dynamics functions are those of the reduced equations: their coordinates
  // must be independent (not solved by the loops). The laws are compiled before the loops are
  // built; the Solved coordinates are already known (and a scene has loops exactly when it has
  // some).
  const bool loops = std::any_of(model.coordinates.begin(), model.coordinates.end(),
                                 [](const Coordinate& c) { return c.kind == MotionKind::Solved; });
  symbols.name = [&model, loops](std::string_view name) -> std::optional<int> {
    if (const int i = model.coordinateIndex(name); i >= 0) {
      if (loops && model.coordinates[std::size_t(i)].kind == MotionKind::Solved)
        return std::nullopt;
      return i;
    }
    return std::nullopt;
  };
  for (const Coordinate& c : model.coordinates) {
    symbols.variableNames.push_back(c.name);
    symbols.variableNames.push_back(c.name + std::string(kRateSuffix));
    if (!loops || c.kind != MotionKind::Solved) symbols.nameCandidates.push_back(c.name);
  }
  symbols.variableKinds = "a coordinate, a coordinate's rate NAME_dot";
  symbols.nameKind = loops ? "free coordinate (one the loops do not solve)" : "coordinate";
  const std::string per = "one per simulated coordinate: " + list;
  symbols.functions = {
      {"gravity", 1, 1, -1, "gravity(coordinate)"},
      {"bias", 1, 1, -1, "bias(coordinate)"},
      {"mass", 2, 2, -1, "mass(coordinate, coordinate)"},
      {"mass_times", 1 + ns, 1, -1, "mass_times(coordinate, u...) with u " + per},
      {"computed_torque", 3 + ns, 1, 3,
       "computed_torque(coordinate, kp, kd, reference...) with a reference of t " + per},
  };
  return Expression::parseWith(text, parameters, parameterNames, symbols);
}

ForceLawState::ForceLawState(const Model& model)
    : model_(model), data_(model), simulated_(simulatedCoordinates(model)) {
  const auto n = Eigen::Index(model.coordinates.size());
  q_ = qd_ = qdd_ = Eigen::VectorXd::Zero(n);
  loops_ = !model.loops.empty();
  independent_at_.assign(model.coordinates.size(), -1);
  const std::vector<int> u = independentCoordinates(model);
  for (std::size_t k = 0; k < u.size(); ++k) independent_at_[std::size_t(u[k])] = int(k);
}

void ForceLawState::set(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        const Eigen::VectorXd& qdd) {
  q_ = q;
  qd_ = qd;
  qdd_ = qdd;
  for (const int k : simulated_) qdd_(k) = 0.0;
  has_g_ = has_h_ = has_M_ = has_p_ = has_G_ = has_Mr_ = false;
}

bool ForceLawState::reduce() {
  if (!has_G_) {
    dead_ = !loopVelocityMap(model_, q_, qd_, G_, c_);
    has_G_ = true;
  }
  return !dead_;
}

double ForceLawState::reduced(const Eigen::VectorXd& tau, int c) {
  return G_.col(independent_at_[std::size_t(c)]).dot(tau);
}

double ForceLawState::reducedMass(int c, int k) {
  if (!has_Mr_) Mr_ = G_.transpose() * mass() * G_, has_Mr_ = true;
  return Mr_(independent_at_[std::size_t(c)], independent_at_[std::size_t(k)]);
}

const Eigen::VectorXd& ForceLawState::gravity() {
  if (!has_g_) g_ = gravityForces(model_, data_, q_), has_g_ = true;
  return g_;
}

// With loops: RNEA(q, qd, c), the bias of the reduced equations before G^T.
const Eigen::VectorXd& ForceLawState::bias() {
  if (!has_h_) h_ = loops_ ? rnea(model_, data_, q_, qd_, c_) : biasForces(model_, data_, q_, qd_);
  has_h_ = true;
  return h_;
}

const Eigen::MatrixXd& ForceLawState::mass() {
  if (!has_M_) M_ = crba(model_, data_, q_), has_M_ = true;
  return M_;
}

// RNEA at the scripted accelerations (the simulated ones zero); with loops, at G udd_p + c (the
// solved coordinates' accelerations from the loops).
const Eigen::VectorXd& ForceLawState::scriptedBias() {
  if (!has_p_) {
    if (loops_) {
      Eigen::VectorXd udd(G_.cols());
      for (std::size_t i = 0; i < independent_at_.size(); ++i)
        if (independent_at_[i] >= 0) udd(independent_at_[i]) = qdd_(Eigen::Index(i));
      p_ = rnea(model_, data_, q_, qd_, G_ * udd + c_);
    } else {
      p_ = rnea(model_, data_, q_, qd_, qdd_);
    }
    has_p_ = true;
  }
  return p_;
}

Jet ForceLawState::variable(int slot) {
  const auto n = int(q_.size());
  return Jet::constant(slot < n ? q_(slot) : qd_(slot - n));
}

Jet ForceLawState::call(int function, const Jet* args, int count) {
  const auto c = Eigen::Index(args[0].v);
  if (loops_) {
    if (!reduce()) return Jet::constant(std::nan(""));  // a dead point: no reduced equations
    switch (function) {
      case kGravity:
        return Jet::constant(reduced(gravity(), int(c)));
      case kBias:
        return Jet::constant(reduced(bias(), int(c)));
      case kMass:
        return Jet::constant(reducedMass(int(c), int(args[1].v)));
      case kMassTimes: {
        double sum = 0.0;
        for (int a = 1; a < count; ++a)
          sum += reducedMass(int(c), simulated_[std::size_t(a - 1)]) * args[a].v;
        return Jet::constant(sum);
      }
      case kComputedTorque: {
        const double kp = args[1].v, kd = args[2].v;
        double sum = reduced(scriptedBias(), int(c));
        for (int a = 3; a < count; ++a) {
          const int k = simulated_[std::size_t(a - 3)];
          const Jet& r = args[a];
          const double u = r.dd + kd * (r.d - qd_(k)) + kp * (r.v - q_(k));
          sum += reducedMass(int(c), k) * u;
        }
        return Jet::constant(sum);
      }
      default:
        return Jet::constant(std::nan(""));
    }
  }
  switch (function) {
    case kGravity:
      return Jet::constant(gravity()(c));
    case kBias:
      return Jet::constant(bias()(c));
    case kMass:
      return Jet::constant(mass()(c, Eigen::Index(args[1].v)));
    case kMassTimes: {
      double sum = 0.0;
      for (int a = 1; a < count; ++a) sum += mass()(c, simulated_[std::size_t(a - 1)]) * args[a].v;
      return Jet::constant(sum);
    }
    case kComputedTorque: {
      const double kp = args[1].v, kd = args[2].v;
      double sum = scriptedBias()(c);
      for (int a = 3; a < count; ++a) {
        const int k = simulated_[std::size_t(a - 3)];
        const Jet& r = args[a];
        const double u = r.dd + kd * (r.d - qd_(k)) + kp * (r.v - q_(k));
        sum += mass()(c, k) * u;
      }
      return Jet::constant(sum);
    }
    default:
      break;
  }
  return Jet::constant(std::nan(""));
}

}  // namespace kinviz
