#include "kinematics/force_law.hpp"

#include <cmath>
#include <string>

#include "kinematics/crba.hpp"
#include "kinematics/rnea.hpp"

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
  symbols.name = [&model](std::string_view name) -> std::optional<int> {
    if (const int i = model.coordinateIndex(name); i >= 0) return i;
    return std::nullopt;
  };
  for (const Coordinate& c : model.coordinates) {
    symbols.variableNames.push_back(c.name);
    symbols.variableNames.push_back(c.name + std::string(kRateSuffix));
    symbols.nameCandidates.push_back(c.name);
  }
  symbols.variableKinds = "a coordinate, a coordinate's rate NAME_dot";
  symbols.nameKind = "coordinate";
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
}

void ForceLawState::set(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        const Eigen::VectorXd& qdd) {
  q_ = q;
  qd_ = qd;
  qdd_ = qdd;
  for (const int k : simulated_) qdd_(k) = 0.0;
  has_g_ = has_h_ = has_M_ = has_p_ = false;
}

const Eigen::VectorXd& ForceLawState::gravity() {
  if (!has_g_) g_ = gravityForces(model_, data_, q_), has_g_ = true;
  return g_;
}

const Eigen::VectorXd& ForceLawState::bias() {
  if (!has_h_) h_ = biasForces(model_, data_, q_, qd_), has_h_ = true;
  return h_;
}

const Eigen::MatrixXd& ForceLawState::mass() {
  if (!has_M_) M_ = crba(model_, data_, q_), has_M_ = true;
  return M_;
}

const Eigen::VectorXd& ForceLawState::scriptedBias() {
  if (!has_p_) p_ = rnea(model_, data_, q_, qd_, qdd_), has_p_ = true;
  return p_;
}

Jet ForceLawState::variable(int slot) {
  const auto n = int(q_.size());
  return Jet::constant(slot < n ? q_(slot) : qd_(slot - n));
}

Jet ForceLawState::call(int function, const Jet* args, int count) {
  const auto c = Eigen::Index(args[0].v);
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
