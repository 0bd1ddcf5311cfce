#include "render/torque_arc_side.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace kinviz::render {

Eigen::Vector3d torqueArcSide(const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
                              const std::vector<Eigen::Vector3d>& blocked) {
  constexpr double kTwoPi = 6.28318530717958647692;
  Eigen::Vector3d e1 = up - up.dot(axis) * axis;
  if (e1.norm() < 1e-6) e1 = axis.unitOrthogonal();
  e1.normalize();
  const Eigen::Vector3d e2 = axis.cross(e1);  // +90 degrees about the axis from e1
  std::vector<double> angles;
  for (const Eigen::Vector3d& d : blocked) {
    const Eigen::Vector3d p = d - d.dot(axis) * axis;
    if (p.norm() < 1e-9 * std::max(1.0, d.norm())) continue;
    angles.push_back(std::atan2(p.dot(e2), p.dot(e1)));
  }
  if (angles.empty()) return e1;
  std::sort(angles.begin(), angles.end());
  double best_gap = -1.0, best_mid = 0.0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double a = angles[i];
    const double b = i + 1 < angles.size() ? angles[i + 1] : angles.front() + kTwoPi;
    const double gap = b - a;
    const double mid = std::remainder(a + 0.5 * gap, kTwoPi);  // in [-pi, pi], 0 is up
    const bool wider = gap > best_gap + 1e-9;
    const bool tie = std::abs(gap - best_gap) <= 1e-9;
    const bool nearer = std::abs(mid) < std::abs(best_mid) - 1e-9;
    const bool same = std::abs(std::abs(mid) - std::abs(best_mid)) <= 1e-9;
    if (wider || (tie && (nearer || (same && mid < best_mid)))) {
      best_gap = gap;
      best_mid = mid;
    }
  }
  return std::cos(best_mid) * e1 + std::sin(best_mid) * e2;
}

}  // namespace kinviz::render
