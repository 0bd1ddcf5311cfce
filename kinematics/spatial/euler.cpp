#include "kinematics/spatial/euler.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace kinviz {

namespace {

// Relative singular-value threshold of the least-squares solve at gimbal lock.
constexpr double kRankThreshold = 1e-6;

void requireValid(const EulerSequence& sequence, const char* where) {
  if (!sequence.isValid()) {
    throw std::invalid_argument(std::string(where) + ": invalid Euler sequence '" +
                                sequence.name() +
                                "' (consecutive axes must differ, e.g. zxz or zyx)");
  }
}

// Every convention is handled in its intrinsic form: extrinsic a-b-c (q1, q2, q3) is intrinsic
// c-b-a (q3, q2, q1).
std::array<int, 3> intrinsicAxes(const EulerSequence& sequence) {
  std::array<int, 3> ax{axisIndex(sequence.axes[0]), axisIndex(sequence.axes[1]),
                        axisIndex(sequence.axes[2])};
  if (!sequence.intrinsic) std::swap(ax[0], ax[2]);
  return ax;
}

Eigen::Vector3d intrinsicOrder(const EulerSequence& sequence, const Eigen::Vector3d& v) {
  return sequence.intrinsic ? v : Eigen::Vector3d(v.z(), v.y(), v.x());
}

Eigen::Matrix3d rot(int axis, double angle) {
  return rotAbout(static_cast<Axis>(axis), angle);
}

Eigen::Vector3d unit(int axis) {
  return Eigen::Vector3d::Unit(axis);
}

// The angle a of M ~ R_axis(a), from the 2x2 block that turns (robust to small errors in M).
double angleAbout(int axis, const Eigen::Matrix3d& M) {
  const int n = (axis + 1) % 3;
  const int p = (axis + 2) % 3;
  return std::atan2(M(p, n) - M(n, p), M(n, n) + M(p, p));
}

// Intrinsic angles of R; at gimbal lock the first (zeroFirst) or the last angle is set to ~0.
EulerAngles intrinsicAngles(const std::array<int, 3>& ax, const Eigen::Matrix3d& R,
                            bool zeroFirst) {
  const int i = ax[0];
  const int j = ax[1];
  const int k = ax[2];
  EulerAngles out;
  double q1 = 0.0;
  double q2 = 0.0;
  if (i != k) {
    // Tait-Bryan: row i of R is (c2 c3, -eps c2 s3, eps s2) in columns (i, j, k).
    const double eps = (j == (i + 1) % 3) ? 1.0 : -1.0;
    const double c2 = std::hypot(R(i, i), R(i, j));
    q2 = std::atan2(eps * R(i, k), c2);
    out.singular = c2 < kEulerSingularityTolerance;
    if (!out.singular) q1 = std::atan2(-eps * R(j, k), R(k, k));
  } else {
    // Proper Euler: column i of R is (c2, s1 s2, -eps c1 s2) in rows (i, j, l).
    const int l = 3 - i - j;
    const double eps = (j == (i + 1) % 3) ? 1.0 : -1.0;
    const double s2 = std::hypot(R(i, j), R(i, l));
    q2 = std::atan2(s2, R(i, i));
    out.singular = s2 < kEulerSingularityTolerance;
    if (!out.singular) q1 = std::atan2(R(j, i), -eps * R(l, i));
  }
  const Eigen::Matrix3d R2 = rot(j, q2);
  if (out.singular && zeroFirst) {
    // At gimbal lock R_j(q2)^T R is a pure turn about axis k by q3 +/- q1: take it all as q3,
    // then q1 (~0) from what remains, for an exact reconstruction.
    const double q3 = angleAbout(k, R2.transpose() * R);
    q1 = angleAbout(i, R * (R2 * rot(k, q3)).transpose());
    out.angles = Eigen::Vector3d(q1, q2, q3);
    return out;
  }
  // At gimbal lock R R_j(q2)^T is a pure turn about axis i by q1 +/- q3: take it all as q1.
  if (out.singular) q1 = angleAbout(i, R * R2.transpose());
  // q3 from what remains: exact reconstruction even where q1 is poorly conditioned.
  const double q3 = angleAbout(k, R2.transpose() * rot(i, q1).transpose() * R);
  out.angles = Eigen::Vector3d(q1, q2, q3);
  return out;
}

// Columns of E for the intrinsic form (axes ax, angles q in that order).
Eigen::Matrix3d intrinsicRateMatrix(const std::array<int, 3>& ax, const Eigen::Vector3d& q,
                                    ExpressedIn frame) {
  Eigen::Matrix3d E;
  if (frame == ExpressedIn::Inertial) {
    // I_omega = e_1 q1' + R_1 e_2 q2' + R_1 R_2 e_3 q3'.
    const Eigen::Matrix3d R1 = rot(ax[0], q(0));
    E.col(0) = unit(ax[0]);
    E.col(1) = R1.col(ax[1]);
    E.col(2) = R1 * rot(ax[1], q(1)).col(ax[2]);
  } else {
    // B_omega = R_3^T R_2^T e_1 q1' + R_3^T e_2 q2' + e_3 q3'.
    const Eigen::Matrix3d R3T = rot(ax[2], -q(2));
    E.col(2) = unit(ax[2]);
    E.col(1) = R3T.col(ax[1]);
    E.col(0) = R3T * rot(ax[1], -q(1)).col(ax[0]);
  }
  return E;
}

Eigen::Matrix3d intrinsicRateMatrixDerivative(const std::array<int, 3>& ax,
                                              const Eigen::Vector3d& q, const Eigen::Vector3d& qd,
                                              ExpressedIn frame) {
  const Eigen::Matrix3d E = intrinsicRateMatrix(ax, q, frame);
  Eigen::Matrix3d Ed;
  if (frame == ExpressedIn::Inertial) {
    // d/dt(R_1 e_2) = q1' e_1 x R_1 e_2;  d/dt(R_1 R_2 e_3) = (q1' E_1 + q2' E_2) x E_3.
    Ed.col(0).setZero();
    Ed.col(1) = qd(0) * E.col(0).cross(E.col(1));
    Ed.col(2) = (qd(0) * E.col(0) + qd(1) * E.col(1)).cross(E.col(2));
  } else {
    // d/dt(R_3^T e_2) = -q3' e_3 x R_3^T e_2;  d/dt(R_3^T R_2^T e_1) = -(q3' E_3 + q2' E_2) x E_1.
    Ed.col(2).setZero();
    Ed.col(1) = -qd(2) * E.col(2).cross(E.col(1));
    Ed.col(0) = -(qd(2) * E.col(2) + qd(1) * E.col(1)).cross(E.col(0));
  }
  return Ed;
}

// Reorders the columns of an intrinsic-form matrix to the sequence's angle order.
Eigen::Matrix3d sequenceColumns(const EulerSequence& sequence, const Eigen::Matrix3d& M) {
  if (sequence.intrinsic) return M;
  Eigen::Matrix3d out;
  out << M.col(2), M.col(1), M.col(0);
  return out;
}

EulerRates solveRates(const Eigen::Matrix3d& E, const Eigen::Vector3d& rhs) {
  EulerRates out;
  out.singular = std::abs(E.determinant()) < kEulerSingularityTolerance;
  if (!out.singular) {
    out.rates = E.partialPivLu().solve(rhs);
  } else {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(E, Eigen::ComputeFullU | Eigen::ComputeFullV);
    svd.setThreshold(kRankThreshold);
    out.rates = svd.solve(rhs);
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// EulerSequence
// ---------------------------------------------------------------------------------------------

std::optional<EulerSequence> EulerSequence::parse(std::string_view text) {
  std::string s;
  for (char ch : text) s.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(ch))));
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return std::nullopt;
  const auto last = s.find_last_not_of(" \t");
  std::string_view rest = std::string_view(s).substr(first, last - first + 1);

  EulerSequence sequence;
  for (const auto& [prefix, intrinsic] :
       {std::pair<std::string_view, bool>{"intrinsic", true}, {"extrinsic", false}}) {
    if (rest.starts_with(prefix)) {
      sequence.intrinsic = intrinsic;
      rest.remove_prefix(prefix.size());
      if (rest.empty() || std::string_view(" \t-_:").find(rest.front()) == std::string_view::npos)
        return std::nullopt;
      while (!rest.empty() &&
             std::string_view(" \t-_:").find(rest.front()) != std::string_view::npos)
        rest.remove_prefix(1);
      break;
    }
  }
  int count = 0;
  bool expectAxis = true;
  for (char ch : rest) {
    if (ch == '-' && !expectAxis) {
      expectAxis = true;
      continue;
    }
    if (count == 3 || ch < 'x' || ch > 'z') return std::nullopt;
    sequence.axes[count++] = static_cast<Axis>(ch - 'x');
    expectAxis = false;
  }
  if (count != 3 || expectAxis || !sequence.isValid()) return std::nullopt;
  return sequence;
}

EulerSequence EulerSequence::fromName(std::string_view text) {
  if (auto sequence = parse(text)) return *sequence;
  throw std::invalid_argument(
      "Euler sequence '" + std::string(text) +
      "': expected three axes from x, y, z with consecutive axes different (e.g. 'zxz', "
      "'z-y-x'), optionally preceded by 'intrinsic' or 'extrinsic' (e.g. 'extrinsic xyz')");
}

std::string EulerSequence::name() const {
  std::string out = intrinsic ? "intrinsic " : "extrinsic ";
  for (Axis a : axes) {
    const int index = axisIndex(a);
    out.push_back(index >= 0 && index < 3 ? axisLetter(a) : '?');
  }
  return out;
}

bool EulerSequence::isTaitBryan() const {
  return axes[0] != axes[2];
}

bool EulerSequence::isValid() const {
  for (Axis a : axes) {
    if (axisIndex(a) < 0 || axisIndex(a) > 2) return false;
  }
  return axes[0] != axes[1] && axes[1] != axes[2];
}

std::span<const EulerSequence> EulerSequence::all() {
  using enum Axis;
  static constexpr std::array<std::array<Axis, 3>, 12> kAxes{{{X, Y, Z},
                                                              {X, Z, Y},
                                                              {Y, X, Z},
                                                              {Y, Z, X},
                                                              {Z, X, Y},
                                                              {Z, Y, X},
                                                              {X, Y, X},
                                                              {X, Z, X},
                                                              {Y, X, Y},
                                                              {Y, Z, Y},
                                                              {Z, X, Z},
                                                              {Z, Y, Z}}};
  static const std::array<EulerSequence, 24> kAll = [] {
    std::array<EulerSequence, 24> out;
    for (std::size_t n = 0; n < 12; ++n) {
      out[n] = EulerSequence{kAxes[n], true};
      out[n + 12] = EulerSequence{kAxes[n], false};
    }
    return out;
  }();
  return kAll;
}

// ---------------------------------------------------------------------------------------------
// Angles <-> rotation matrix
// ---------------------------------------------------------------------------------------------

Eigen::Matrix3d eulerToRotation(const EulerSequence& sequence, const Eigen::Vector3d& angles) {
  requireValid(sequence, "eulerToRotation");
  const std::array<int, 3> ax = intrinsicAxes(sequence);
  const Eigen::Vector3d q = intrinsicOrder(sequence, angles);
  return rot(ax[0], q(0)) * rot(ax[1], q(1)) * rot(ax[2], q(2));
}

EulerAngles rotationToEuler(const EulerSequence& sequence, const Eigen::Matrix3d& R_IB) {
  requireValid(sequence, "rotationToEuler");
  requireRotationMatrix(R_IB, "rotationToEuler");
  // The sequence's third angle is the intrinsic form's first one for extrinsic sequences.
  EulerAngles out = intrinsicAngles(intrinsicAxes(sequence), R_IB, !sequence.intrinsic);
  out.angles = intrinsicOrder(sequence, out.angles);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Rates and accelerations
// ---------------------------------------------------------------------------------------------

Eigen::Matrix3d eulerRateMatrix(const EulerSequence& sequence, const Eigen::Vector3d& angles,
                                ExpressedIn frame) {
  requireValid(sequence, "eulerRateMatrix");
  return sequenceColumns(sequence, intrinsicRateMatrix(intrinsicAxes(sequence),
                                                       intrinsicOrder(sequence, angles), frame));
}

Eigen::Matrix3d eulerRateMatrixDerivative(const EulerSequence& sequence,
                                          const Eigen::Vector3d& angles,
                                          const Eigen::Vector3d& rates, ExpressedIn frame) {
  requireValid(sequence, "eulerRateMatrixDerivative");
  return sequenceColumns(sequence, intrinsicRateMatrixDerivative(
                                       intrinsicAxes(sequence), intrinsicOrder(sequence, angles),
                                       intrinsicOrder(sequence, rates), frame));
}

Eigen::Vector3d eulerRatesToAngularVelocity(const EulerSequence& sequence,
                                            const Eigen::Vector3d& angles,
                                            const Eigen::Vector3d& rates, ExpressedIn frame) {
  return eulerRateMatrix(sequence, angles, frame) * rates;
}

Eigen::Vector3d eulerAccelerationsToAngularAcceleration(const EulerSequence& sequence,
                                                        const Eigen::Vector3d& angles,
                                                        const Eigen::Vector3d& rates,
                                                        const Eigen::Vector3d& accelerations,
                                                        ExpressedIn frame) {
  return eulerRateMatrix(sequence, angles, frame) * accelerations +
         eulerRateMatrixDerivative(sequence, angles, rates, frame) * rates;
}

EulerRates angularVelocityToEulerRates(const EulerSequence& sequence, const Eigen::Vector3d& angles,
                                       const Eigen::Vector3d& omega, ExpressedIn frame) {
  return solveRates(eulerRateMatrix(sequence, angles, frame), omega);
}

EulerRates angularAccelerationToEulerAccelerations(const EulerSequence& sequence,
                                                   const Eigen::Vector3d& angles,
                                                   const Eigen::Vector3d& rates,
                                                   const Eigen::Vector3d& alpha,
                                                   ExpressedIn frame) {
  return solveRates(eulerRateMatrix(sequence, angles, frame),
                    alpha - eulerRateMatrixDerivative(sequence, angles, rates, frame) * rates);
}

}  // namespace kinviz
