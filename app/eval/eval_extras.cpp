#include "app/eval/eval_extras.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/cli/args.hpp"

namespace kinviz {

namespace {

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

}  // namespace

JacobianTarget jacobianTarget(const Model& model, const std::string& name) {
  JacobianTarget t;
  t.point = model.pointIndex(name);
  if (t.point < 0) t.frame = model.frameIndex(name);
  if (!t.any())
    throw UsageError("option --jacobian: '" + name +
                     "' is neither a point nor a frame of the scene, expected one of its points "
                     "or frames");
  return t;
}

EvalExtras::EvalExtras(const Scene& scene, JacobianTarget target)
    : jacobian(target), checks(singularityChecks(scene.model, scene.show.planar)) {
  std::vector<int> bodies;
  for (const int b : scene.show.instant_centres)
    if (std::find(bodies.begin(), bodies.end(), b) == bodies.end()) bodies.push_back(b);
  for (std::size_t i = 0; i < bodies.size(); ++i)
    for (std::size_t j = i + 1; j < bodies.size(); ++j)
      centre_pairs.emplace_back(bodies[i], bodies[j]);
}

std::string coordinateUnit(const Model& model, int coordinate) {
  std::string unit;
  for (const Node& n : model.nodes)
    if (n.coordinate == coordinate && n.joint != AxisJoint::Fixed)
      unit = n.joint == AxisJoint::Revolute ? "rad" : "m";
  return unit;
}

EvalJacobian evalJacobian(const Model& model, const Data& data, const JacobianTarget& target,
                          const Eigen::Matrix3d& R_FI, const IndependentRates& rates) {
  EvalJacobian out;
  out.coordinates = rates.independent;
  if (target.point >= 0) {
    const Point& p = model.points[std::size_t(target.point)];
    out.linear = R_FI *
                 pointJacobian(model, data, p.frame, pointInFrame(model, data, target.point)) *
                 rates.S;
  } else {
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = frameJacobian(model, data, target.frame);
    out.angular = R_FI * J.topRows<3>() * rates.S;
    out.linear = R_FI * J.bottomRows<3>() * rates.S;
  }
  return out;
}

Eigen::Vector3d lostDirection(const RankFlag& flag) {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (Eigen::Index k = 0; k < std::min<Eigen::Index>(3, flag.left.size()); ++k)
    d(k) = flag.left(k);
  return d;
}

void appendEvalExtrasText(std::ostream& os, const Scene& scene, const Data& data,
                          const EvalExtras& extras, int in, const TextStyle& style) {
  const Model& m = scene.model;
  const NodeState F = frameState(m, data, in);
  const Eigen::Matrix3d R_FI = F.R_IN.transpose();
  const auto pos = [&](const Eigen::Vector3d& I_r) -> Eigen::Vector3d {
    return R_FI * (I_r - F.I_r_ON);
  };
  if (!extras.centre_pairs.empty()) os << "\ninstant centres (relative, Kennedy)\n";
  for (const auto& [i, j] : extras.centre_pairs) {
    const Icr icr = relativeIcr(frameState(m, data, i), frameState(m, data, j));
    os << "  " << padded(m.frames[std::size_t(i)].name + " " + m.frames[std::size_t(j)].name, 22)
       << (icr.at_rest       ? std::string("none (at rest relative to each other)")
           : icr.at_infinity ? "at infinity, direction " + textVec(R_FI * icr.direction)
                             : textVec(pos(icr.I_r_OC)))
       << "\n";
  }
  if (!m.quadrotors.empty()) os << "\nquadrotors (rotor thrusts as flown, capped)\n";
  for (std::size_t i = 0; i < m.quadrotors.size(); ++i) {
    const RotorThrusts& f = data.quadrotors[i].thrust;
    const ThrustAndMoment u = mix(m.quadrotors[i].body, f);
    char buf[200];
    std::snprintf(buf, sizeof buf, "f %12.6f %12.6f %12.6f %12.6f N, thrust %12.6f N, torque ",
                  f(0), f(1), f(2), f(3), u.u1);
    os << "  " << padded(m.quadrotors[i].frame_name, 18) << buf << textVec(u.u2) << " N m\n";
  }
  for (std::size_t b = 0; b < m.bases.size(); ++b) {
    const BaseInputMap map = baseInputMap(m, data, int(b));
    const std::string& name = m.bases[b].name;
    os << "\nmobile base " << name << ": body twist (v_x, v_y, omega in " << name << ") = J ("
       << map.inputs[0] << ", " << map.inputs[1] << ")\n";
    os << "  " << padded("inputs", 22) << map.inputs[0] << " " << textShort(map.u(0)) << " "
       << map.units[0] << ", " << map.inputs[1] << " " << textShort(map.u(1)) << " " << map.units[1]
       << "\n";
    appendTextBlock(os, "  input jacobian J", map.J, 24);
    os << "  " << padded("body twist", 22) << textVec(map.twist) << " (m/s, m/s, rad/s)\n"
       << "  " << padded("rolling constraint", 22)
       << "A(q) q' = -sin(theta) x' + cos(theta) y' = 0 (it cannot move sideways)\n"
       << "  " << padded("", 22) << "A(q) " << textVec(map.constraint)
       << ", A(q) q' = " << textShort(map.constraint_value) << " m/s\n";
  }
  const SingularityChecks& c = extras.checks;
  if (!extras.jacobian.any() && c.gimbals.empty() && c.arm_points.empty() && !c.loops) return;
  const IndependentRates rates = independentRates(m, data);
  if (extras.jacobian.any()) {
    const JacobianTarget& t = extras.jacobian;
    const EvalJacobian J = evalJacobian(m, data, t, R_FI, rates);
    os << "\njacobian of " << (t.point >= 0 ? "point " : "frame ")
       << (t.point >= 0 ? m.points[std::size_t(t.point)].name : m.frames[std::size_t(t.frame)].name)
       << " (columns: d/d(rate) of the independent coordinates, in "
       << m.frames[std::size_t(in)].name << ")\n";
    for (std::size_t k = 0; k < J.coordinates.size(); ++k) {
      os << "  " << padded(m.coordinates[std::size_t(J.coordinates[k])].name, 18);
      if (t.frame >= 0) os << "angular " << textVec(J.angular.col(Eigen::Index(k))) << "  ";
      os << "linear " << textVec(J.linear.col(Eigen::Index(k))) << "\n";
    }
  }
  if (c.gimbals.empty() && c.arm_points.empty() && !c.loops) return;
  const Singularities s = evaluateSingularities(m, data, c, rates);
  os << "\nsingularities\n";
  char buf[200];
  const double ang = style.degrees ? 180.0 / 3.14159265358979323846 : 1.0;
  const char* a = style.degrees ? "deg" : "rad";
  for (std::size_t k = 0; k < c.gimbals.size(); ++k) {
    std::snprintf(buf, sizeof buf, "middle angle %12.6f %s, %10.6f %s from gimbal lock%s\n",
                  ang * s.gimbals[k].middle_angle, a, ang * s.gimbals[k].distance, a,
                  s.gimbals[k].near ? "  NEAR GIMBAL LOCK" : "");
    os << "  " << padded("joint " + m.frames[std::size_t(c.gimbals[k].frame)].name, 22) << buf;
  }
  char threshold[120];
  std::snprintf(threshold, sizeof threshold, "  NEAR SINGULAR (sigma min < %g sigma max)",
                kRankRatio);
  char roundoff[120];
  std::snprintf(roundoff, sizeof roundoff, "  SINGULAR (sigma min <= %g sigma max: round-off)",
                kRoundOffRankRatio);
  for (std::size_t k = 0; k < c.arm_points.size(); ++k) {
    const RankFlag& f = s.arms[k];
    std::snprintf(buf, sizeof buf, "jacobian sigma min %12.6g max %12.6g%s\n", f.sigma_min,
                  f.sigma_max,
                  f.singular ? roundoff
                  : f.near   ? threshold
                             : "");
    os << "  " << padded("point " + m.points[std::size_t(c.arm_points[k])].name, 22) << buf;
    if (!f.near) continue;
    // What is lost: the direction the point cannot move in, and the rates that do not move it.
    os << "  " << padded("", 22) << "lost direction " << textVec(R_FI * lostDirection(f)) << " (in "
       << m.frames[std::size_t(in)].name << "), rates that "
       << (f.singular ? "do not move it:" : "hardly move it:");
    for (std::size_t r = 0; r < rates.independent.size() && Eigen::Index(r) < f.right.size(); ++r)
      os << " " << m.coordinates[std::size_t(rates.independent[r])].name << " "
         << textShort(f.right(Eigen::Index(r)));
    os << "\n";
  }
  if (c.loops) {
    std::snprintf(buf, sizeof buf, "constraint jacobian sigma min %12.6g max %12.6g%s\n",
                  s.loops.sigma_min, s.loops.sigma_max,
                  s.loops.singular ? "  TOGGLE (singular: round-off)"
                  : s.loops.near   ? "  NEAR TOGGLE"
                                   : "");
    os << "  " << padded("loops", 22) << buf;
    if (!loopRatesDefined(m, data))
      os << "  " << padded("", 22)
         << "AT THE TOGGLE: the rates and accelerations of the loop (nan above) are not defined\n";
  }
}

bool loopRatesDefined(const Model& model, const Data& data) {
  for (std::size_t i = 0; i < model.coordinates.size(); ++i)
    if (model.coordinates[i].kind == MotionKind::Solved && std::isnan(data.q[i].d)) return false;
  return true;
}

}  // namespace kinviz
