#include "app/eval/eval_extras.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/cli/args.hpp"

namespace kinviz {

namespace {

std::string textVec(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%12.6f %12.6f %12.6f)", v.x() == 0 ? 0.0 : v.x(),
                v.y() == 0 ? 0.0 : v.y(), v.z() == 0 ? 0.0 : v.z());
  return buf;
}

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
    out.linear = R_FI * pointJacobian(model, data, p.frame, p.position) * rates.S;
  } else {
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = frameJacobian(model, data, target.frame);
    out.angular = R_FI * J.topRows<3>() * rates.S;
    out.linear = R_FI * J.bottomRows<3>() * rates.S;
  }
  return out;
}

void appendEvalExtrasText(std::ostream& os, const Scene& scene, const Data& data,
                          const EvalExtras& extras, int in) {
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
  for (std::size_t k = 0; k < c.gimbals.size(); ++k) {
    std::snprintf(buf, sizeof buf, "middle angle %12.6f rad, %10.6f rad from gimbal lock%s\n",
                  s.gimbals[k].middle_angle, s.gimbals[k].distance,
                  s.gimbals[k].near ? "  NEAR GIMBAL LOCK" : "");
    os << "  " << padded("joint " + m.frames[std::size_t(c.gimbals[k].frame)].name, 22) << buf;
  }
  for (std::size_t k = 0; k < c.arm_points.size(); ++k) {
    std::snprintf(buf, sizeof buf, "jacobian sigma min %12.6g max %12.6g%s\n", s.arms[k].sigma_min,
                  s.arms[k].sigma_max,
                  s.arms[k].near ? "  NEAR SINGULAR (stretched or folded)" : "");
    os << "  " << padded("point " + m.points[std::size_t(c.arm_points[k])].name, 22) << buf;
  }
  if (c.loops) {
    std::snprintf(buf, sizeof buf, "constraint jacobian sigma min %12.6g max %12.6g%s\n",
                  s.loops.sigma_min, s.loops.sigma_max, s.loops.near ? "  NEAR TOGGLE" : "");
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
