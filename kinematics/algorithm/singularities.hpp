#pragma once
// Singularity flags of an evaluated state: gimbal lock of the three-angle (Euler or Tait-Bryan)
// joints, points whose Jacobian loses rank (a stretched or folded arm), and the loops' constraint
// Jacobian near a toggle (dead) position. Which of them a scene has depends only on its
// structure (singularityChecks); their values on the state (evaluateSingularities).
//
// Thresholds (docs/eval-json.md):
//   gimbal lock   the three rotation axes in I span a volume |det [a1 a2 a3]| = |cos q2|
//                 (Tait-Bryan) or |sin q2| (proper Euler); distance = asin of it, the angle from
//                 q2 to the nearest singular middle angle; near when distance < 1 degree.
//   arm           singular values of the point's Jacobian with respect to the independent
//                 coordinates' rates (rows x, y of I in a planar scene, x, y, z otherwise);
//                 near_singular when sigma_min < 1e-2 sigma_max, singular when sigma_min
//                 <= 1e-12 sigma_max (round-off), with the singular vectors of sigma_min.
//   loop toggle   singular values of the constraint Jacobian with respect to the Solved
//                 coordinates; near_toggle when sigma_min < 1e-2 sigma_max.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/independent_rates.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

inline constexpr double kGimbalLockDistance = 3.14159265358979323846 / 180.0;  ///< 1 degree
inline constexpr double kRankRatio = 1e-2;  ///< sigma_min / sigma_max of arms and loops

/// What a scene is checked for.
struct SingularityChecks {
  struct Gimbal {
    int frame = -1;                        ///< a spherical or free joint's frame
    std::array<int, 3> nodes{-1, -1, -1};  ///< its three rotation nodes, in chain order
  };
  std::vector<Gimbal> gimbals;
  /// Points that at least as many independent coordinates move as the task has dimensions
  /// (2 planar, 3 spatial): their Jacobian can lose rank. Not the points a mobile base carries.
  std::vector<int> arm_points;
  bool loops = false;  ///< the scene has Solved coordinates and loop equations
  bool planar = true;
};

SingularityChecks singularityChecks(const Model& model, bool planar);

struct GimbalFlag {
  double middle_angle = 0.0;  ///< q2 (rad)
  double distance = 0.0;      ///< to the nearest singular middle angle (rad)
  bool near = false;
};
/// sigma_min / sigma_max at or below which a Jacobian is singular, not merely near it: the rank
/// is lost up to round-off (a stretched two-link arm gives about 1e-17).
inline constexpr double kRoundOffRankRatio = 1e-12;

struct RankFlag {
  double sigma_min = 0.0, sigma_max = 0.0;
  bool near = false;      ///< sigma_min < kRankRatio sigma_max (singular ones included)
  bool singular = false;  ///< sigma_min <= kRoundOffRankRatio sigma_max
  /// The singular vectors of sigma_min: `left` the task direction the Jacobian hardly reaches
  /// (the lost direction of motion; for loops, of the constraint equations), `right` the rates
  /// that hardly move it. Unit; the sign makes the entry largest in magnitude positive.
  Eigen::VectorXd left, right;
};

struct Singularities {
  std::vector<GimbalFlag> gimbals;  ///< as SingularityChecks::gimbals
  std::vector<RankFlag> arms;       ///< as SingularityChecks::arm_points
  RankFlag loops;                   ///< when SingularityChecks::loops
};

/// The flags at the evaluated state `data` (forward kinematics must have run); `rates` of the
/// same state (independent_rates.hpp).
Singularities evaluateSingularities(const Model& model, const Data& data,
                                    const SingularityChecks& checks, const IndependentRates& rates);

}  // namespace kinviz
