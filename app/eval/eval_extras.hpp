#pragma once
// The parts of `kinviz eval` beyond the state of frames and points: the relative instant
// centres of the bodies a scene lists under show.instant_centres (every pair, Kennedy), the
// Jacobian of one point or frame on request (--jacobian), the rotor thrusts of quadrotors, and
// the singularity flags (kinematics/algorithm/singularities.hpp). One walk, walkEvalExtras, feeds
// the JSON tree of quantities.cpp; appendEvalExtrasText writes the same numbers for the text
// output. docs/eval-json.md describes the keys.

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "app/eval/eval_text.hpp"
#include "kinematics/algorithm/icr.hpp"
#include "kinematics/algorithm/singularities.hpp"
#include "kinematics/bases/base_input_map.hpp"
#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/multibody/independent_rates.hpp"
#include "kinematics/multibody/jacobians.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {

/// The object of `eval --jacobian NAME`: a point of the scene or, when no point has the name, a
/// frame. Unset: no Jacobian.
struct JacobianTarget {
  int point = -1;
  int frame = -1;
  bool any() const { return point >= 0 || frame >= 0; }
};

/// The point or frame called `name`, points first; throws UsageError (option --jacobian) when
/// the scene has neither.
JacobianTarget jacobianTarget(const Model& model, const std::string& name);

/// Whether the rates of the loops' solved coordinates are defined: false at a toggle, where
/// closeLoops leaves them NaN (kinematics/multibody/loop_closure.hpp).
bool loopRatesDefined(const Model& model, const Data& data);

/// What the extras of one scene and request are; fixed per scene (the JSON tree's structure).
struct EvalExtras {
  EvalExtras(const Scene& scene, JacobianTarget jacobian);
  std::vector<std::pair<int, int>> centre_pairs;  ///< (body i, body j) of show.instant_centres
  JacobianTarget jacobian;
  SingularityChecks checks;
};

/// The Jacobian of the target with respect to the independent coordinates' rates, components in
/// the frame R_FI: rows 0-2 angular (a frame only), then 3 linear rows (point velocity or the
/// frame origin's). J * qdot_independent equals the reported velocities.
struct EvalJacobian {
  Eigen::MatrixXd angular, linear;  ///< 3 x independent (angular empty for a point)
  std::vector<int> coordinates;     ///< the independent coordinates, one per column
};
EvalJacobian evalJacobian(const Model& model, const Data& data, const JacobianTarget& target,
                          const Eigen::Matrix3d& R_FI, const IndependentRates& rates);

/// Unit of a coordinate's value: "rad", "m" or "".
std::string coordinateUnit(const Model& model, int coordinate);

/// The lost direction of an arm's Jacobian in I (its rows are x, y of I in a planar scene).
Eigen::Vector3d lostDirection(const RankFlag& flag);

/// Appends the extras to the walk of quantities.cpp (its Sink interface), after "vectors".
/// `pos` maps a point in I to the frame of expression, R_FI turns vectors.
template <typename Sink, typename Pos>
void walkEvalExtras(const Scene& scene, const Data& data, const EvalExtras& extras, int in,
                    const Pos& pos, const Eigen::Matrix3d& R_FI, Sink& sink) {
  const Model& m = scene.model;
  if (!extras.centre_pairs.empty()) {
    sink.begin("instant_centres", false);
    int open = -1;
    for (const auto& [i, j] : extras.centre_pairs) {
      if (i != open) {
        if (open >= 0) sink.end();
        sink.begin(m.frames[std::size_t(i)].name, false);
        open = i;
      }
      const Icr icr = relativeIcr(frameState(m, data, i), frameState(m, data, j));
      sink.begin(m.frames[std::size_t(j)].name, true);
      const int rest = sink.boolean("at_rest", icr.at_rest);
      const int inf = sink.boolean("at_infinity", icr.at_infinity);
      sink.vec("direction", R_FI * icr.direction, "", {{rest, 0.0}, {inf, 1.0}});
      sink.vec("position", pos(icr.I_r_OC), "m", {{rest, 0.0}, {inf, 0.0}});
      sink.end();
    }
    sink.end();
    sink.end();
  }
  if (!m.quadrotors.empty()) {
    // The rotor thrusts as flown (capped), and the thrust and moment they make.
    sink.begin("quadrotors", false);
    for (std::size_t i = 0; i < m.quadrotors.size(); ++i) {
      const QuadrotorSpec& q = m.quadrotors[i];
      const RotorThrusts& f = data.quadrotors[i].thrust;
      const ThrustAndMoment u = mix(q.body, f);
      sink.begin(q.frame_name, true);
      for (int k = 0; k < 4; ++k) sink.number("f" + std::to_string(k + 1), f(k), "N");
      sink.number("thrust", u.u1, "N");
      sink.vec("torque", u.u2, "N m");
      sink.end();
    }
    sink.end();
  }
  if (!m.bases.empty()) {
    // What the inputs do: the input Jacobian to the body twist and the rolling constraint.
    sink.begin("mobile_bases", false);
    for (std::size_t b = 0; b < m.bases.size(); ++b) {
      const BaseInputMap map = baseInputMap(m, data, int(b));
      sink.begin(m.bases[b].name, false);
      sink.begin("inputs", true);
      for (int k = 0; k < 2; ++k)
        sink.number(map.inputs[std::size_t(k)], map.u(k), map.units[std::size_t(k)]);
      sink.end();
      sink.begin("input_jacobian", true);
      for (int k = 0; k < 2; ++k) sink.vec(map.inputs[std::size_t(k)], map.J.col(k), "");
      sink.end();
      sink.vec("body_twist", map.twist, "");
      sink.vec("constraint", map.constraint, "");
      sink.number("constraint_value", map.constraint_value, "m/s");
      sink.end();
    }
    sink.end();
  }
  if (!extras.jacobian.any() && extras.checks.gimbals.empty() && extras.checks.arm_points.empty() &&
      !extras.checks.loops)
    return;
  const IndependentRates rates = independentRates(m, data);
  if (extras.jacobian.any()) {
    const JacobianTarget& t = extras.jacobian;
    const EvalJacobian J = evalJacobian(m, data, t, R_FI, rates);
    sink.begin("jacobian", false);
    sink.text(t.point >= 0 ? "point" : "frame", t.point >= 0 ? m.points[std::size_t(t.point)].name
                                                             : m.frames[std::size_t(t.frame)].name);
    sink.text("in", m.frames[std::size_t(in)].name);
    const auto block = [&](const char* key, const Eigen::MatrixXd& M, bool angular) {
      sink.begin(key, false);
      for (std::size_t k = 0; k < J.coordinates.size(); ++k) {
        const std::string u = coordinateUnit(m, J.coordinates[k]);
        // d(omega)/d(qdot): 1 per rad, rad/m per m; d(v)/d(qdot): m/rad per rad, 1 per m.
        const std::string unit = angular ? (u == "m" ? "rad/m" : "") : (u == "rad" ? "m/rad" : "");
        sink.vec(m.coordinates[std::size_t(J.coordinates[k])].name, M.col(Eigen::Index(k)), unit);
      }
      sink.end();
    };
    if (t.frame >= 0) block("angular", J.angular, true);
    block("linear", J.linear, false);
    sink.end();
  }
  const SingularityChecks& c = extras.checks;
  if (c.gimbals.empty() && c.arm_points.empty() && !c.loops) return;
  const Singularities s = evaluateSingularities(m, data, c, rates);
  sink.begin("singularities", false);
  if (!c.gimbals.empty()) {
    sink.begin("gimbal_lock", false);
    for (std::size_t k = 0; k < c.gimbals.size(); ++k) {
      sink.begin(m.frames[std::size_t(c.gimbals[k].frame)].name, true);
      sink.number("middle_angle", s.gimbals[k].middle_angle, "rad");
      sink.number("distance", s.gimbals[k].distance, "rad");
      sink.boolean("near", s.gimbals[k].near);
      sink.end();
    }
    sink.end();
  }
  if (!c.arm_points.empty()) {
    sink.begin("arm", false);
    for (std::size_t k = 0; k < c.arm_points.size(); ++k) {
      sink.begin(m.points[std::size_t(c.arm_points[k])].name, true);
      const RankFlag& f = s.arms[k];
      sink.number("sigma_min", f.sigma_min, "");
      sink.number("sigma_max", f.sigma_max, "");
      sink.boolean("near_singular", f.near);
      sink.boolean("singular", f.singular);
      sink.vec("lost_direction", R_FI * lostDirection(f), "");
      sink.begin("null_rates", true);
      for (std::size_t c = 0; c < rates.independent.size(); ++c)
        sink.number(m.coordinates[std::size_t(rates.independent[c])].name,
                    c < std::size_t(f.right.size()) ? f.right(Eigen::Index(c)) : 0.0, "");
      sink.end();
      sink.end();
    }
    sink.end();
  }
  if (c.loops) {
    sink.begin("loop_toggle", true);
    sink.number("sigma_min", s.loops.sigma_min, "");
    sink.number("sigma_max", s.loops.sigma_max, "");
    sink.boolean("near_toggle", s.loops.near);
    sink.boolean("rates_defined", loopRatesDefined(m, data));
    sink.boolean("singular", s.loops.singular);
    sink.end();
  }
  sink.end();
}

/// The text of `kinviz eval` for the extras (nothing when the scene has none): sections
/// "instant centres", "jacobian" and "singularities".
void appendEvalExtrasText(std::ostream& os, const Scene& scene, const Data& data,
                          const EvalExtras& extras, int in, const TextStyle& style = {});

}  // namespace kinviz
