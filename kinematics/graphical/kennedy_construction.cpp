#include "kinematics/graphical/kennedy_construction.hpp"

#include <cmath>
#include <limits>

#include "kinematics/algorithm/icr.hpp"
#include "kinematics/graphical/link_joints.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz {

namespace {

/// A line of two homogeneous points is degenerate (the points coincide) below this norm, two
/// lines meet nowhere (they are one line) below it: unit-norm homogeneous vectors throughout.
constexpr double kDegenerate = 1e-9;
/// A meeting point farther than 1e10 scene lengths is at infinity.
constexpr double kInfinity = 1e-10;

KennedyCentre fromHomogeneous(const Eigen::Vector3d& h, double length) {
  KennedyCentre c;
  const double xy = h.head<2>().norm();
  if (std::abs(h.z()) <= kInfinity * xy) {
    c.at_infinity = true;
    c.direction = Eigen::Vector3d(h.x(), h.y(), 0.0) / xy;
    // A direction has no sign; keep one (x > 0, or y > 0 on the y axis) so reports are stable.
    if (c.direction.x() < 0.0 || (c.direction.x() == 0.0 && c.direction.y() < 0.0))
      c.direction = -c.direction;
  } else {
    c.I_r_OC = Eigen::Vector3d(h.x() / h.z(), h.y() / h.z(), 0.0) * length;
  }
  return c;
}

}  // namespace

int KennedyConstruction::pairIndex(int i, int j) const {
  if (i > j) std::swap(i, j);
  const int n = int(bodies.size());
  return i * n - i * (i + 1) / 2 + (j - i - 1);
}

Eigen::Vector3d homogeneousCentre(const KennedyCentre& c, double length) {
  const Eigen::Vector3d h =
      c.at_infinity ? Eigen::Vector3d(c.direction.x(), c.direction.y(), 0.0)
                    : Eigen::Vector3d(c.I_r_OC.x() / length, c.I_r_OC.y() / length, 1.0);
  return h.normalized();
}

KennedyConstruction kennedyConstruction(const Model& model, const Data& data,
                                        const std::vector<int>& bodies) {
  KennedyConstruction out;
  out.bodies = bodies;
  const int n = int(bodies.size());
  out.centres.resize(std::size_t(n * (n - 1) / 2));
  std::vector<int> link(bodies.size());
  for (int i = 0; i < n; ++i) link[std::size_t(i)] = linkOf(model, bodies[std::size_t(i)]).root;
  const auto bodyOfLink = [&](int root) {
    for (int i = 0; i < n; ++i)
      if (link[std::size_t(i)] == root) return i;
    return -1;
  };

  // The primary centres, from the joints.
  const std::vector<LinkJoint> joints = linkJoints(model);
  double length = 1.0;
  for (std::size_t q = 0; q < joints.size(); ++q) {
    const LinkJoint& jt = joints[q];
    const int i = bodyOfLink(jt.a), j = bodyOfLink(jt.b);
    if (i < 0 || j < 0 || i == j) continue;
    KennedyCentre& c = out.centres[std::size_t(out.pairIndex(i, j))];
    if (c.source != KennedyCentre::Source::Unknown) continue;  // one joint per pair suffices
    const NodeState A = frameState(model, data, jt.a);
    KennedyCentre found;
    if (jt.kind == LinkJoint::Kind::Pin) {
      found.source = KennedyCentre::Source::Pin;
      found.I_r_OC = A.R_IN * jt.L_r_a + A.I_r_ON;
      found.I_r_OC.z() = 0.0;
    } else if (jt.kind == LinkJoint::Kind::Slider) {
      found.source = KennedyCentre::Source::Slider;
      found.at_infinity = true;
      const Eigen::Vector3d axis = A.R_IN * jt.a_axis;
      found.direction = Eigen::Vector3d(-axis.y(), axis.x(), 0.0).normalized();
      if (found.direction.x() < 0.0 || (found.direction.x() == 0.0 && found.direction.y() < 0.0))
        found.direction = -found.direction;
    } else {
      // Rolling without slipping: the point of contact, where the relative velocity vanishes.
      const Icr icr = relativeIcr(A, frameState(model, data, jt.b));
      if (icr.at_rest) continue;
      found.source = KennedyCentre::Source::Rolling;
      found.at_infinity = icr.at_infinity;
      found.I_r_OC = Eigen::Vector3d(icr.I_r_OC.x(), icr.I_r_OC.y(), 0.0);
      found.direction = icr.direction;
    }
    found.joint = int(q);
    c = found;
    if (!c.at_infinity) length = std::max(length, c.I_r_OC.norm());
  }

  // The secondary centres: each from the two Kennedy lines that meet at the widest angle.
  const auto known = [&](int a, int b) {
    return out.centres[std::size_t(out.pairIndex(a, b))].source != KennedyCentre::Source::Unknown;
  };
  const auto point = [&](int a, int b) {
    return homogeneousCentre(out.centres[std::size_t(out.pairIndex(a, b))], length);
  };
  for (bool progress = true; progress;) {
    progress = false;
    for (int i = 0; i < n && !progress; ++i)
      for (int j = i + 1; j < n && !progress; ++j) {
        if (known(i, j)) continue;
        std::vector<std::pair<int, Eigen::Vector3d>> lines;  // (k, the line I_ik I_kj)
        for (int k = 0; k < n; ++k) {
          if (k == i || k == j || !known(i, k) || !known(k, j)) continue;
          const Eigen::Vector3d line = point(i, k).cross(point(k, j));
          if (line.norm() > kDegenerate) lines.emplace_back(k, line.normalized());
        }
        double best = kDegenerate;
        Eigen::Vector3d meet = Eigen::Vector3d::Zero();
        int bk = -1, bl = -1;
        for (std::size_t a = 0; a < lines.size(); ++a)
          for (std::size_t b = a + 1; b < lines.size(); ++b) {
            const Eigen::Vector3d m = lines[a].second.cross(lines[b].second);
            if (m.norm() > best) {
              best = m.norm();
              meet = m;
              bk = lines[a].first;
              bl = lines[b].first;
            }
          }
        if (bk < 0) continue;
        KennedyCentre c = fromHomogeneous(meet.normalized(), length);
        c.source = KennedyCentre::Source::Kennedy;
        c.step = int(out.order.size());
        c.k = bk;
        c.l = bl;
        out.centres[std::size_t(out.pairIndex(i, j))] = c;
        out.order.emplace_back(i, j);
        progress = true;
      }
  }
  return out;
}

double angularVelocityRatio(const KennedyConstruction& k, int i, int j) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const KennedyCentre &gi = k.centre(0, i), &gj = k.centre(0, j), &ij = k.centre(i, j);
  for (const KennedyCentre* c : {&gi, &gj, &ij})
    if (c->source == KennedyCentre::Source::Unknown) return nan;
  if (gi.at_infinity) return nan;  // link i translates: omega_i = 0
  if (ij.at_infinity) return 1.0;  // i and j translate relative to each other
  if (gj.at_infinity) return 0.0;  // link j translates
  const Eigen::Vector3d a = ij.I_r_OC - gi.I_r_OC, b = ij.I_r_OC - gj.I_r_OC;
  const double bb = b.squaredNorm();
  if (bb == 0.0) return nan;  // I_ij = I_0j: then I_0i too, the three links turn as one
  return a.dot(b) / bb;
}

}  // namespace kinviz
