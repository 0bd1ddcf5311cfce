#include "kinematics/motion/keyframes.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kinviz {

namespace {

// The shortest text that reads back as x ("1", "0.25", "1e+16", "nan"), never 300 digits.
std::string numberText(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// Quintic Hermite piece on [0, h] with end values, velocities and accelerations:
// coefficients c0..c5 of p(s) = sum c_j s^j.
std::array<double, 6> quinticPiece(double h, double p0, double v0, double a0, double p1, double v1,
                                   double a1) {
  const double dp = p1 - p0;
  const double h2 = h * h;
  const double h3 = h2 * h;
  return {p0,
          v0,
          0.5 * a0,
          (20.0 * dp - (8.0 * v1 + 12.0 * v0) * h - (3.0 * a0 - a1) * h2) / (2.0 * h3),
          (-30.0 * dp + (14.0 * v1 + 16.0 * v0) * h + (3.0 * a0 - 2.0 * a1) * h2) / (2.0 * h3 * h),
          (12.0 * dp - 6.0 * (v1 + v0) * h - (a0 - a1) * h2) / (2.0 * h3 * h2)};
}

// Third and fourth derivatives of a piece at s = 0 and s = h.
struct PieceEnds {
  double jerk0, snap0, jerk1, snap1;
};
PieceEnds pieceEnds(const std::array<double, 6>& c, double h) {
  return {6.0 * c[3], 24.0 * c[4], 6.0 * c[3] + 24.0 * c[4] * h + 60.0 * c[5] * h * h,
          24.0 * c[4] + 120.0 * c[5] * h};
}

}  // namespace

Interpolation interpolationFromName(std::string_view name) {
  if (name == "cubic") return Interpolation::Cubic;
  if (name == "quintic") return Interpolation::Quintic;
  throw std::invalid_argument("unknown interpolation '" + std::string(name) +
                              "', expected 'cubic' or 'quintic'");
}

std::string_view interpolationName(Interpolation interpolation) {
  return interpolation == Interpolation::Cubic ? "cubic" : "quintic";
}

Keyframes::Keyframes(std::vector<double> times, std::vector<double> values,
                     Interpolation interpolation)
    : times_(std::move(times)), values_(std::move(values)), interpolation_(interpolation) {
  if (times_.empty()) throw std::invalid_argument("keyframes: need at least one key, got none");
  if (times_.size() != values_.size()) {
    throw std::invalid_argument("keyframes: " + std::to_string(times_.size()) + " times but " +
                                std::to_string(values_.size()) + " values");
  }
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const std::string where = "keyframes: key index " + std::to_string(k) + ": ";
    if (!std::isfinite(times_[k])) {
      throw std::invalid_argument(where + "time " + numberText(times_[k]) + " is not finite");
    }
    if (!std::isfinite(values_[k])) {
      throw std::invalid_argument(where + "value " + numberText(values_[k]) + " is not finite");
    }
    if (k > 0 && !(times_[k] > times_[k - 1])) {
      throw std::invalid_argument(where + "time " + numberText(times_[k]) +
                                  " is not after the previous key's time " +
                                  numberText(times_[k - 1]) + " (times must increase strictly)");
    }
  }
  if (times_.size() < 2) return;
  if (interpolation_ == Interpolation::Cubic) {
    buildCubic();
  } else {
    buildQuintic();
  }
}

Keyframes Keyframes::fromPairs(const std::vector<std::pair<double, double>>& keys,
                               Interpolation interpolation) {
  std::vector<double> times;
  std::vector<double> values;
  times.reserve(keys.size());
  values.reserve(keys.size());
  for (const auto& [t, q] : keys) {
    times.push_back(t);
    values.push_back(q);
  }
  return Keyframes(std::move(times), std::move(values), interpolation);
}

// Clamped cubic spline, q'(t_0) = q'(t_n) = 0. Unknowns: second derivatives M_k at the keys,
// from the tridiagonal system (h_k = t_{k+1} - t_k, d_k = (q_{k+1} - q_k) / h_k):
//   2 h_0 M_0 + h_0 M_1                                = 6 d_0
//   h_{k-1} M_{k-1} + 2 (h_{k-1} + h_k) M_k + h_k M_{k+1} = 6 (d_k - d_{k-1})
//   h_{n-1} M_{n-1} + 2 h_{n-1} M_n                     = -6 d_{n-1}
// It is strictly diagonally dominant, so the Thomas algorithm needs no pivoting.
void Keyframes::buildCubic() {
  const std::size_t n = times_.size();  // keys, >= 2
  std::vector<double> h(n - 1), d(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = times_[k + 1] - times_[k];
    d[k] = (values_[k + 1] - values_[k]) / h[k];
  }
  std::vector<double> lower(n, 0.0), diag(n, 0.0), upper(n, 0.0), rhs(n, 0.0);
  diag[0] = 2.0 * h[0];
  upper[0] = h[0];
  rhs[0] = 6.0 * d[0];
  for (std::size_t k = 1; k + 1 < n; ++k) {
    lower[k] = h[k - 1];
    diag[k] = 2.0 * (h[k - 1] + h[k]);
    upper[k] = h[k];
    rhs[k] = 6.0 * (d[k] - d[k - 1]);
  }
  lower[n - 1] = h[n - 2];
  diag[n - 1] = 2.0 * h[n - 2];
  rhs[n - 1] = -6.0 * d[n - 2];
  for (std::size_t k = 1; k < n; ++k) {
    const double m = lower[k] / diag[k - 1];
    diag[k] -= m * upper[k - 1];
    rhs[k] -= m * rhs[k - 1];
  }
  std::vector<double> moment(n);
  moment[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) moment[k] = (rhs[k] - upper[k] * moment[k + 1]) / diag[k];

  coefficients_.resize(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    coefficients_[k] = {values_[k],
                        d[k] - h[k] * (2.0 * moment[k] + moment[k + 1]) / 6.0,
                        0.5 * moment[k],
                        (moment[k + 1] - moment[k]) / (6.0 * h[k]),
                        0.0,
                        0.0};
  }
  checkFinite();
}

// Complete quintic spline: each piece is the quintic Hermite interpolant of (q, q', q'') at its
// two keys, so q, q', q'' are continuous by construction; the unknown q'_k, q''_k at the inner
// keys come from continuity of q''' and q'''' there (two equations per inner key, a banded
// system solved by sparse LU). Rows are scaled by h^3, h^4 and unknowns by h, h^2 (h the local
// key spacing) so that the system is well conditioned whatever the time unit.
void Keyframes::buildQuintic() {
  const std::size_t n = times_.size();  // keys, >= 2
  const std::size_t inner = n - 2;
  std::vector<double> h(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) h[k] = times_[k + 1] - times_[k];
  std::vector<double> vel(n, 0.0), acc(n, 0.0);

  if (inner > 0) {
    // Local scale of inner key k (1..n-2).
    auto scale = [&h](std::size_t k) { return 0.5 * (h[k - 1] + h[k]); };
    // Jerk and snap at both ends of piece k as affine functions of its end data: evaluated once
    // with the unknowns zero (constant part) and once per unit unknown (linear part).
    const int m = static_cast<int>(2 * inner);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<std::size_t>(m) * 6);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);

    for (std::size_t k = 1; k + 1 < n; ++k) {
      const int row = static_cast<int>(2 * (k - 1));
      const double sk = scale(k);
      const double row_scale[2] = {sk * sk * sk, sk * sk * sk * sk};
      // Equation: end of piece k-1 minus start of piece k, for jerk (row) and snap (row + 1).
      auto add = [&](std::size_t piece, bool at_end, double sign) {
        const double hp = h[piece];
        const double p0 = values_[piece];
        const double p1 = values_[piece + 1];
        // The key values enter only the constant part; the linear part is evaluated with them
        // zero, so that it does not vanish in the roundoff of huge values (e - base at q ~ 1e16
        // was 0 and left the matrix singular).
        auto ends = [&](double q0, double q1, double v0, double a0, double v1, double a1) {
          const PieceEnds e = pieceEnds(quinticPiece(hp, q0, v0, a0, q1, v1, a1), hp);
          return at_end ? std::array<double, 2>{e.jerk1, e.snap1}
                        : std::array<double, 2>{e.jerk0, e.snap0};
        };
        const std::array<double, 2> base = ends(p0, p1, 0.0, 0.0, 0.0, 0.0);
        for (int r = 0; r < 2; ++r) rhs(row + r) -= sign * row_scale[r] * base[r];
        // Unknowns of the piece's two keys (end keys are fixed at zero and carry no column).
        for (int side = 0; side < 2; ++side) {
          const std::size_t key = piece + static_cast<std::size_t>(side);
          if (key == 0 || key == n - 1) continue;
          const double sc = scale(key);
          const double col_scale[2] = {1.0 / sc, 1.0 / (sc * sc)};  // v = x/sc, a = x/sc^2
          for (int u = 0; u < 2; ++u) {
            double args[4] = {0.0, 0.0, 0.0, 0.0};  // v0, a0, v1, a1
            args[2 * side + u] = col_scale[u];
            const std::array<double, 2> e = ends(0.0, 0.0, args[0], args[1], args[2], args[3]);
            const int col = static_cast<int>(2 * (key - 1)) + u;
            for (int r = 0; r < 2; ++r)
              entries.emplace_back(row + r, col, sign * row_scale[r] * e[r]);
          }
        }
      };
      add(k - 1, true, 1.0);
      add(k, false, -1.0);
    }
    Eigen::SparseMatrix<double> a(m, m);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(a);
    // The matrix depends on the key spacings only (scaled to O(1)), so it is nonsingular for any
    // keys; a failure is still an error, never an unchecked solve.
    if (lu.info() != Eigen::Success)
      throw std::invalid_argument("keyframes: the quintic spline system could not be solved");
    const Eigen::VectorXd x = lu.solve(rhs);
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const double sk = scale(k);
      vel[k] = x(static_cast<int>(2 * (k - 1))) / sk;
      acc[k] = x(static_cast<int>(2 * (k - 1)) + 1) / (sk * sk);
    }
  }

  coefficients_.resize(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    coefficients_[k] =
        quinticPiece(h[k], values_[k], vel[k], acc[k], values_[k + 1], vel[k + 1], acc[k + 1]);
  }
  checkFinite();
}

// Keys near the largest double (1e308) or spaced by 1e-300 overflow the slopes and the
// polynomial coefficients; such a track is refused rather than evaluated to inf or NaN. For
// 0 <= s <= h every partial sum of Horner's scheme for p, p', p'' is bounded by
// sum_j j^m |c_j| h^(j-m) (m = 0, 1, 2), so these bounds being finite means that evaluate()
// answers finite numbers at every t.
void Keyframes::checkFinite() const {
  for (std::size_t k = 0; k < coefficients_.size(); ++k) {
    const double h = times_[k + 1] - times_[k];
    const std::array<double, 6>& c = coefficients_[k];
    bool finite = std::isfinite(h);
    for (int m = 0; m < 3 && finite; ++m) {
      double bound = 0.0;
      for (int j = m; j < 6; ++j) {
        bound +=
            std::pow(double(j), m) * std::fabs(c[static_cast<std::size_t>(j)]) * std::pow(h, j - m);
      }
      finite = std::isfinite(bound);
    }
    if (!finite) {
      throw std::invalid_argument(
          "keyframes: key index " + std::to_string(k + 1) + ": the " +
          std::string(interpolationName(interpolation_)) + " spline from value " +
          numberText(values_[k]) + " to " + numberText(values_[k + 1]) + " in " + numberText(h) +
          " s overflows a double, expected smaller values or wider key spacing");
    }
  }
}

Jet Keyframes::evaluate(double t) const {
  if (std::isnan(t)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  if (times_.size() == 1 || t < times_.front()) return Jet::constant(values_.front());
  if (t >= times_.back()) return Jet::constant(values_.back());
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const auto k = static_cast<std::size_t>(it - times_.begin()) - 1;
  const std::array<double, 6>& c = coefficients_[k];
  const double s = t - times_[k];
  // Horner's scheme for p, p', p''.
  double p = c[5];
  double dp = 0.0;
  double ddp = 0.0;
  for (int j = 4; j >= 0; --j) {
    ddp = ddp * s + 2.0 * dp;
    dp = dp * s + p;
    p = p * s + c[static_cast<std::size_t>(j)];
  }
  return {p, dp, ddp};
}

}  // namespace kinviz
