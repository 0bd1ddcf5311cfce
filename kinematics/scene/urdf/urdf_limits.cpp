#include "kinematics/scene/urdf/urdf_limits.hpp"

#include <cmath>
#include <sstream>

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/urdf/urdf_robot.hpp"

namespace kinviz {

namespace {

// q(t) of a motion of t, or nothing (simulated, solved, a mobile base's signal).
std::optional<double> valueAt(const Model& m, const Coordinate& c, double t) {
  switch (c.kind) {
    case MotionKind::Constant:
      return c.value;
    case MotionKind::Expression:
      return c.expression->evaluate(t).v;
    case MotionKind::Keyframes:
      return c.keyframes->evaluate(t).v;
    case MotionKind::Linked:
      if (c.link.coordinate < 0) return std::nullopt;
      if (const auto q = valueAt(m, m.coordinates[std::size_t(c.link.coordinate)], t))
        return c.link.scale * *q + c.link.offset;
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

}  // namespace

void checkUrdfLimits(const UrdfRobot& robot, BuildContext& b) {
  const Model& m = b.scene.model;
  const double t0 = m.start_time, t1 = m.end_time;
  const double fps = b.scene.fps > 0 ? b.scene.fps : 30.0;
  const long frames = std::max(1L, long(std::ceil((t1 - t0) * fps)));
  for (const UrdfLimit& limit : robot.limits) {
    const int ci = m.coordinateIndex(limit.coordinate);
    if (ci < 0) continue;
    const Coordinate& c = m.coordinates[std::size_t(ci)];
    // A bound on the work: at most 10^5 samples per joint (docs/limits.md).
    const long n = std::min(frames, 100000L);
    for (long k = 0; k <= n; ++k) {
      const double t = k == n ? t1 : t0 + (t1 - t0) * double(k) / double(n);
      const auto q = valueAt(m, c, t);
      if (!q) break;
      const double tol = 1e-12 * std::max(1.0, std::abs(*q));
      if (*q >= limit.lower - tol && *q <= limit.upper + tol) continue;
      const bool low = *q < limit.lower;
      // Where the motion is written: the coordinate's motion (or the joint in the URDF).
      const SourceLocation at = c.where;
      std::ostringstream os;
      if (c.kind == MotionKind::Constant || c.kind == MotionKind::Linked) {
        os << robot.source << ":" << limit.line << ":1";
      } else if (at.command_line) {
        os << "--set:1:" << at.column;
      } else {
        os << b.source << ":" << at.line << ":" << at.column;
      }
      os << ": warning: joint '" << limit.coordinate << "' reaches " << *q << " at t = " << t
         << " s, beyond its " << (low ? "lower" : "upper") << " limit "
         << (low ? limit.lower : limit.upper) << " (" << robot.source << ":" << limit.line
         << "); kinviz shows the motion as given";
      b.scene.notes.push_back(os.str());
      break;
    }
  }
}

}  // namespace kinviz
