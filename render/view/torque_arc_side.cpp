#include "render/view/torque_arc_side.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace kinviz::render {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;

// One free angle: from the blocked direction `key`, counterclockwise about the axis, `width`
// wide, its middle `mid` (radians from up, in [-pi, pi]).
struct Gap {
  int key;
  double width, mid;
};

// The plane of the arc (e1: up projected into it, e2: +90 degrees about the axis) and its free
// angles in the order of their starts.
struct Gaps {
  Eigen::Vector3d e1, e2;
  std::vector<Gap> gaps;
};

Gaps gapsAt(const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
            const std::vector<BlockedDirection>& blocked) {
  Gaps out;
  Eigen::Vector3d e1 = up - up.dot(axis) * axis;
  if (e1.norm() < 1e-6) e1 = axis.unitOrthogonal();
  out.e1 = e1.normalized();
  out.e2 = axis.cross(out.e1);
  std::vector<std::pair<double, int>> angles;
  for (const BlockedDirection& b : blocked) {
    const Eigen::Vector3d& d = b.direction;
    const Eigen::Vector3d p = d - d.dot(axis) * axis;
    if (p.norm() < 1e-9 * std::max(1.0, d.norm())) continue;
    angles.push_back({std::atan2(p.dot(out.e2), p.dot(out.e1)), b.key});
  }
  std::sort(angles.begin(), angles.end());
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double a = angles[i].first;
    const double b = i + 1 < angles.size() ? angles[i + 1].first : angles.front().first + kTwoPi;
    const double gap = b - a;
    out.gaps.push_back({angles[i].second, gap, std::remainder(a + 0.5 * gap, kTwoPi)});
  }
  return out;
}

// The widest free angle, ties to the one nearest up, then clockwise of it; -1 if none.
int widest(const std::vector<Gap>& gaps) {
  double best_gap = -1.0, best_mid = 0.0;
  int best = -1;
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    const double gap = gaps[i].width, mid = gaps[i].mid;
    const bool wider = gap > best_gap + 1e-9;
    const bool tie = std::abs(gap - best_gap) <= 1e-9;
    const bool nearer = std::abs(mid) < std::abs(best_mid) - 1e-9;
    const bool same = std::abs(std::abs(mid) - std::abs(best_mid)) <= 1e-9;
    if (wider || (tie && (nearer || (same && mid < best_mid)))) {
      best_gap = gap;
      best_mid = mid;
      best = int(i);
    }
  }
  return best;
}

// The key of widest(gaps), -1 if none.
int widestKey(const std::vector<Gap>& gaps) {
  const int w = widest(gaps);
  return w < 0 ? -1 : gaps[std::size_t(w)].key;
}

}  // namespace

ArcSide chooseArcSide(const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
                      const std::vector<BlockedDirection>& blocked, int keep_gap) {
  const Gaps g = gapsAt(axis, up, blocked);
  if (g.gaps.empty()) return {g.e1, -1};
  int chosen = -1;
  if (keep_gap >= 0)
    for (std::size_t i = 0; i < g.gaps.size(); ++i)
      if (g.gaps[i].key == keep_gap) chosen = int(i);
  if (chosen < 0) chosen = widest(g.gaps);
  const Gap& gap = g.gaps[std::size_t(chosen)];
  return {std::cos(gap.mid) * g.e1 + std::sin(gap.mid) * g.e2, gap.key};
}

Eigen::Vector3d torqueArcSide(const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
                              const std::vector<Eigen::Vector3d>& blocked) {
  std::vector<BlockedDirection> keyed;
  for (std::size_t i = 0; i < blocked.size(); ++i) keyed.push_back({blocked[i], int(i)});
  return chooseArcSide(axis, up, keyed).direction;
}

int steadyArcGap(const std::vector<ArcInstant>& instants) {
  std::vector<Gaps> at;
  std::map<int, double> narrowest;  // per key: its free angle's smallest width so far
  for (const ArcInstant& i : instants) {
    at.push_back(gapsAt(i.axis, i.up, i.blocked));
    for (const Gap& g : at.back().gaps) narrowest.emplace(g.key, INFINITY);
  }
  if (narrowest.empty()) return -1;
  for (const Gaps& g : at) {
    for (auto& [key, width] : narrowest) {
      double here = 0.0;  // absent at this instant
      for (const Gap& gap : g.gaps)
        if (gap.key == key) here = gap.width;
      width = std::min(width, here);
    }
  }
  double best = -1.0;
  for (const auto& [key, width] : narrowest) best = std::max(best, width);
  if (!(best > 0.0)) return widestKey(at.front().gaps);
  // Of the equally wide ones (all present at every instant), the one whose middle is nearest up
  // at the first instant, then clockwise of it: chooseArcSide's rule among them.
  std::vector<Gap> tied;
  for (const Gap& g : at.front().gaps) {
    const auto it = narrowest.find(g.key);
    if (it != narrowest.end() && it->second >= best - 1e-9) tied.push_back({g.key, best, g.mid});
  }
  return widestKey(tied);
}

}  // namespace kinviz::render
