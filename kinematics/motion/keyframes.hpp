#pragma once
// Keyframe tracks: a scalar q(t) through given (time, value) keys, smooth between them, with
// exact derivatives from the polynomial pieces.
//
// Cubic:   the C2 cubic spline through the keys with zero velocity at the first and last key
//          ("clamped"; of all C2 interpolants with these end velocities it minimises the
//          integral of q''^2). Acceleration at the end keys is in general not zero, so where
//          the track starts and stops holding its end value q'' jumps.
// Quintic: the C4 quintic spline through the keys with zero velocity and zero acceleration at
//          the first and last key (the complete quintic spline; it minimises the integral of
//          q'''^2). Holding the end values afterwards keeps q, q', q'' continuous everywhere.
// Two keys give the smoothstep 3s^2 - 2s^3 (cubic) or 10s^3 - 15s^4 + 6s^5 (quintic).
// Before the first key and after the last the track holds the end value with zero derivatives;
// a single key is a constant.

#include <array>
#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

#include "kinematics/motion/jet.hpp"

namespace kinviz {

/// How a keyframe track interpolates between its keys.
enum class Interpolation {
  Cubic,    ///< C2 cubic spline, zero end velocity
  Quintic,  ///< C4 quintic spline, zero end velocity and acceleration
};

/// The interpolation named "cubic" or "quintic"; throws std::invalid_argument otherwise.
Interpolation interpolationFromName(std::string_view name);
/// "cubic" or "quintic".
std::string_view interpolationName(Interpolation interpolation);

/// A scalar track through keys (t_k, q_k), t_k strictly increasing; a copyable value type.
class Keyframes {
 public:
  /// Builds the spline; throws std::invalid_argument on no keys, different lengths, non-finite
  /// numbers, times that do not increase strictly, or keys whose spline overflows a double
  /// (naming the offending index). Any finite keys give finite numbers or this error.
  Keyframes(std::vector<double> times, std::vector<double> values,
            Interpolation interpolation = Interpolation::Cubic);
  /// The same from (time, value) pairs.
  static Keyframes fromPairs(const std::vector<std::pair<double, double>>& keys,
                             Interpolation interpolation = Interpolation::Cubic);

  /// q(t), q'(t), q''(t): exact derivatives of the piece containing t, the later piece at a
  /// key (so at startTime the first polynomial, at endTime and after it the held end value);
  /// before startTime the first value, all derivatives zero.
  Jet evaluate(double t) const;

  /// Number of keys (>= 1).
  std::size_t size() const { return times_.size(); }
  /// Key times, strictly increasing.
  const std::vector<double>& times() const { return times_; }
  /// Key values.
  const std::vector<double>& values() const { return values_; }
  /// The interpolation the track was built with.
  Interpolation interpolation() const { return interpolation_; }
  /// Time of the first key.
  double startTime() const { return times_.front(); }
  /// Time of the last key.
  double endTime() const { return times_.back(); }

 private:
  void buildCubic();
  void buildQuintic();
  /// Throws std::invalid_argument when a piece's coefficients or its q, q', q'' overflow.
  void checkFinite() const;

  std::vector<double> times_;
  std::vector<double> values_;
  /// Per piece k: q(t) = sum_j c[j] s^j with s = t - t_k (unused high coefficients are 0).
  std::vector<std::array<double, 6>> coefficients_;
  Interpolation interpolation_;
};

}  // namespace kinviz
