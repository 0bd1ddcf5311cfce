#include "kinematics/quadrotor/quadrotor_law.hpp"

#include <cmath>
#include <optional>

#include "kinematics/spatial/euler.hpp"
#include "kinematics/spatial/rotation.hpp"

namespace kinviz {

namespace {

// The slots of the names (quadrotor_law.hpp), the definitions from kLet on.
enum Slot {
  kCoordinate = 0,  // 6: x, y, z, then the angles
  kRate = 6,        // 6: their rates
  kOmega = 12,      // 3
  kRotation = 15,   // 9: R11, R12, ..., R33
  kMass = 24,
  kGravity = 25,
  kInertia = 26,  // 3
  kLet = 29,
};

enum Function { kDot = 0, kDdot, kAttitudeError };

constexpr const char* kRateSuffix = "_dot";

// The fixed names and their slots (not the coordinates).
std::optional<int> fixedSlot(std::string_view name) {
  static const char* const omega[] = {"omega_x", "omega_y", "omega_z"};
  static const char* const inertia[] = {"Ixx", "Iyy", "Izz"};
  for (int i = 0; i < 3; ++i) {
    if (name == omega[i]) return kOmega + i;
    if (name == inertia[i]) return kInertia + i;
  }
  if (name.size() == 3 && name[0] == 'R' && name[1] >= '1' && name[1] <= '3' && name[2] >= '1' &&
      name[2] <= '3')
    return kRotation + 3 * (name[1] - '1') + (name[2] - '1');
  if (name == "mass") return kMass;
  if (name == "gravity") return kGravity;
  return std::nullopt;
}

}  // namespace

ExpressionSymbols quadrotorSymbols(const std::array<std::string, 6>& coordinates,
                                   const std::vector<QuadrotorLaw::Definition>& let) {
  std::vector<std::string> lets;
  std::vector<bool> timeOnly;
  for (const QuadrotorLaw::Definition& d : let) {
    lets.push_back(d.name);
    timeOnly.push_back(d.time_only);
  }
  ExpressionSymbols symbols;
  symbols.variable = [coordinates, lets](std::string_view name) -> std::optional<int> {
    for (int i = 0; i < 6; ++i) {
      if (name == coordinates[std::size_t(i)]) return kCoordinate + i;
      if (name == coordinates[std::size_t(i)] + kRateSuffix) return kRate + i;
    }
    if (const std::optional<int> slot = fixedSlot(name)) return slot;
    for (std::size_t i = 0; i < lets.size(); ++i)
      if (name == lets[i]) return kLet + int(i);
    return std::nullopt;
  };
  symbols.timeOnly = [timeOnly](int slot) {
    return slot >= kLet && timeOnly[std::size_t(slot - kLet)];
  };
  symbols.name = [](std::string_view name) -> std::optional<int> {
    if (name == "x") return 0;
    if (name == "y") return 1;
    if (name == "z") return 2;
    return std::nullopt;
  };
  for (const std::string& c : coordinates) {
    symbols.variableNames.push_back(c);
    symbols.variableNames.push_back(c + kRateSuffix);
  }
  for (const char* n : {"omega_x", "omega_y", "omega_z", "mass", "gravity", "Ixx", "Iyy", "Izz"})
    symbols.variableNames.emplace_back(n);
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j) symbols.variableNames.push_back("R" + std::to_string(10 * i + j));
  symbols.variableNames.insert(symbols.variableNames.end(), lets.begin(), lets.end());
  symbols.nameCandidates = {"x", "y", "z"};
  symbols.variableKinds =
      "a coordinate of the quadrotor or its rate NAME_dot, omega_x, omega_y, omega_z, R11 ... R33, "
      "mass, gravity, Ixx, Iyy, Izz, a 'let' name";
  symbols.nameKind = "body axis (x, y or z)";
  symbols.functions = {
      {"dot", 1, 0, 0, "dot(expression of t)"},
      {"ddot", 1, 0, 0, "ddot(expression of t)"},
      {"attitude_error", 4, 1, -1, "attitude_error(axis, q1, q2, q3) with axis x, y or z"},
  };
  return symbols;
}

QuadrotorLawState::QuadrotorLawState(const QuadrotorBody& body, const EulerSequence& sequence,
                                     const QuadrotorLaw& law)
    : body_(body), sequence_(sequence), law_(law), let_(law.let.size()) {}

const Eigen::Vector3d& QuadrotorLawState::angles() {
  if (!has_angles_) angles_ = rotationToEuler(sequence_, R_).angles, has_angles_ = true;
  return angles_;
}

const Eigen::Vector3d& QuadrotorLawState::rates() {
  if (!has_rates_) {
    rates_ =
        angularVelocityToEulerRates(sequence_, angles(), state_->omega, ExpressedIn::Body).rates;
    has_rates_ = true;
  }
  return rates_;
}

RotorThrusts QuadrotorLawState::demanded(double t, const QuadrotorState& s) {
  state_ = &s;
  R_ = s.attitude.toRotationMatrix();
  has_angles_ = has_rates_ = false;
  for (std::size_t k = 0; k < law_.let.size(); ++k) let_[k] = law_.let[k].value.evaluate(t, *this);
  for (int i = 0; i < 4; ++i) inputs_(i) = law_.inputs[std::size_t(i)].evaluate(t, *this).v;
  state_ = nullptr;
  if (law_.rotors) return inputs_;
  return unmix(body_, {inputs_(0), inputs_.tail<3>()});
}

Jet QuadrotorLawState::variable(int slot) {
  const QuadrotorState& s = *state_;
  if (slot < kRate) return Jet::constant(slot < 3 ? s.position(slot) : angles()(slot - 3));
  if (slot < kOmega) {
    const int k = slot - kRate;
    return Jet::constant(k < 3 ? s.velocity(k) : rates()(k - 3));
  }
  if (slot < kRotation) return Jet::constant(s.omega(slot - kOmega));
  if (slot < kMass) {
    const int k = slot - kRotation;
    return Jet::constant(R_(k / 3, k % 3));
  }
  if (slot == kMass) return Jet::constant(body_.mass);
  if (slot == kGravity) return Jet::constant(body_.gravity.norm());
  if (slot < kLet) return Jet::constant(body_.inertia(slot - kInertia, slot - kInertia));
  return let_[std::size_t(slot - kLet)];
}

Jet QuadrotorLawState::call(int function, const Jet* args, int /*count*/) {
  switch (function) {
    case kDot:
      return Jet::constant(args[0].d);
    case kDdot:
      return Jet::constant(args[0].dd);
    case kAttitudeError: {
      const Eigen::Matrix3d R_d =
          eulerToRotation(sequence_, Eigen::Vector3d(args[1].v, args[2].v, args[3].v));
      const Eigen::Matrix3d S = R_d.transpose() * R_ - R_.transpose() * R_d;
      const Eigen::Vector3d e = 0.5 * vee(S);
      return Jet::constant(e(Eigen::Index(args[0].v)));
    }
    default:
      break;
  }
  return Jet::constant(std::nan(""));
}

}  // namespace kinviz
