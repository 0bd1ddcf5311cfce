// eval's extras through the quantities of `eval --json`: the Jacobian times the independent
// coordinates' rates is the reported velocity (to 1e-12), the relative instant centres are
// where both bodies' velocities agree and report rest and infinity distinctly, and the
// singularity flags appear for the scenes that can have them, and quadrotors report the capped
// thrusts they fly with.
#include "app/eval/eval_extras.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/cli/args.hpp"
#include "app/eval/quantities.hpp"
#include "app/io/scene_source.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "tests/example_names.hpp"

namespace kinviz {
namespace {

const char* kXyz[] = {"x", "y", "z"};

double at(const QuantitySet& q, const std::vector<double>& values, const std::string& path) {
  const int c = q.columnIndex(path);
  EXPECT_GE(c, 0) << path;
  return c < 0 ? NAN : values[std::size_t(q.columns()[std::size_t(c)].slot)];
}

Eigen::Vector3d vec(const QuantitySet& q, const std::vector<double>& values,
                    const std::string& path) {
  return {at(q, values, path + ".x"), at(q, values, path + ".y"), at(q, values, path + ".z")};
}

// Checks J qdot_i = the reported velocity (and angular velocity of a frame) of one target.
void expectJacobianTimesRatesIsVelocity(const Scene& scene, const std::string& target, int in,
                                        double t) {
  const Model& m = scene.model;
  const JacobianTarget jt = jacobianTarget(m, target);
  QuantitySet q(scene, in, in > 0, jt);
  std::vector<double> values;
  q.evaluate(t, values);
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  int columns = 0;
  for (std::size_t c = 0; c < m.coordinates.size(); ++c) {
    const std::string name = m.coordinates[c].name;
    if (q.columnIndex("jacobian.linear." + name + ".x") < 0) continue;
    ++columns;
    const double qd = at(q, values, "coordinates." + name + ".qd");
    v += vec(q, values, "jacobian.linear." + name) * qd;
    if (jt.frame >= 0) w += vec(q, values, "jacobian.angular." + name) * qd;
  }
  EXPECT_GT(columns, 0);
  const Eigen::Vector3d reported = jt.point >= 0 ? vec(q, values, "points." + target + ".velocity")
                                                 : vec(q, values, "frames." + target + ".velocity");
  const double scale = 1.0 + reported.norm();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], reported[k], 1e-12 * scale) << kXyz[k];
  if (jt.frame >= 0) {
    const Eigen::Vector3d omega = vec(q, values, "frames." + target + ".angular_velocity");
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(w[k], omega[k], 1e-12 * (1.0 + omega.norm()));
  }
}

TEST(EvalExtras, JacobianTimesIndependentRatesIsTheReportedVelocity) {
  for (const std::string& name : test_support::exampleNames()) {
    SCOPED_TRACE(name);
    const Scene scene = loadScene(name);
    const Model& m = scene.model;
    const double t = m.start_time + 0.37 * (m.end_time - m.start_time);
    for (const Point& p : m.points) {
      SCOPED_TRACE(p.name);
      if (m.frameIndex(p.name) >= 0) continue;  // the name would pick the point anyway
      expectJacobianTimesRatesIsVelocity(scene, p.name, 0, t);
      expectJacobianTimesRatesIsVelocity(scene, p.name, int(m.frames.size()) - 1, t);
    }
    for (std::size_t f = 1; f < m.frames.size(); ++f) {
      SCOPED_TRACE(m.frames[f].name);
      if (m.pointIndex(m.frames[f].name) >= 0) continue;
      expectJacobianTimesRatesIsVelocity(scene, m.frames[f].name, 0, t);
      expectJacobianTimesRatesIsVelocity(scene, m.frames[f].name, int(f), t);
    }
  }
}

TEST(EvalExtras, JacobianColumnsAreTheIndependentCoordinates) {
  const Scene scene = loadScene("four_bar");
  QuantitySet q(scene, 0, false, jacobianTarget(scene.model, "K"));
  EXPECT_GE(q.columnIndex("jacobian.linear.theta2.x"), 0);
  EXPECT_EQ(q.columnIndex("jacobian.linear.theta3.x"), -1);   // solved
  EXPECT_EQ(q.columnIndex("jacobian.angular.theta2.x"), -1);  // a point has no angular part
  EXPECT_THROW(jacobianTarget(scene.model, "nope"), UsageError);
  // A frame of the scene: angular and linear parts.
  QuantitySet f(scene, 0, false, jacobianTarget(scene.model, "coupler"));
  EXPECT_GE(f.columnIndex("jacobian.angular.theta2.z"), 0);
}

const char* kSliderPair = R"(
name: pair
frames:
  - name: slider
    joint: {type: prismatic, axis: x, coordinate: s, motion: "0.5*t"}
  - name: glued
    parent: slider
    position: [0, 0.2, 0]
  - name: crank
    position: [0.5, 0.2, 0]
    joint: {type: revolute, axis: z, coordinate: phi, motion: "2*t"}
show:
  instant_centres: [I, slider, glued, crank, slider]
)";

TEST(EvalExtras, InstantCentresOfEveryPairWithRestAndInfinityApart) {
  const Scene scene = parseScene(kSliderPair, "pair.yaml");
  QuantitySet q(scene);
  std::vector<double> values;
  q.evaluate(1.0, values);
  std::string json;
  q.appendJson(json, values, true);
  const YAML::Node root = YAML::Load(json);
  const YAML::Node ic = root["instant_centres"];
  ASSERT_TRUE(ic.IsMap()) << json;
  // Pairs in the listed order, each once (the repeated slider is dropped).
  EXPECT_EQ(ic.size(), 3u);  // first bodies I, slider, glued
  EXPECT_EQ(ic["I"].size(), 3u);
  EXPECT_EQ(ic["glued"].size(), 1u);
  // The slider translates relative to I: at infinity, perpendicular to its velocity (+x).
  const YAML::Node is = ic["I"]["slider"];
  EXPECT_FALSE(is["at_rest"].as<bool>());
  EXPECT_TRUE(is["at_infinity"].as<bool>());
  EXPECT_FALSE(is["position"]);
  EXPECT_DOUBLE_EQ(std::abs(is["direction"][1].as<double>()), 1.0);
  // glued is fixed to the slider: at rest relative to it, neither position nor direction.
  const YAML::Node sg = ic["slider"]["glued"];
  EXPECT_TRUE(sg["at_rest"].as<bool>());
  EXPECT_FALSE(sg["at_infinity"].as<bool>());
  EXPECT_FALSE(sg["position"]);
  EXPECT_FALSE(sg["direction"]);
  // The crank turns about its pivot: the centre I-crank is the pivot.
  const YAML::Node ik = ic["I"]["crank"];
  EXPECT_FALSE(ik["at_infinity"].as<bool>());
  EXPECT_NEAR(ik["position"][0].as<double>(), 0.5, 1e-15);
  EXPECT_NEAR(ik["position"][1].as<double>(), 0.2, 1e-15);
  // Relative centres are where both velocities agree.
  Data d(scene.model);
  evaluate(scene.model, d, 1.0);
  const NodeState a = frameState(scene.model, d, 1), b = frameState(scene.model, d, 3);
  Eigen::Vector3d c;
  for (int k = 0; k < 3; ++k) c[k] = ic["slider"]["crank"]["position"][k].as<double>();
  const Eigen::Vector3d va = a.I_v_N + a.I_omega_IN.cross(c - a.I_r_ON);
  const Eigen::Vector3d vb = b.I_v_N + b.I_omega_IN.cross(c - b.I_r_ON);
  EXPECT_LT((va - vb).norm(), 1e-12);
}

TEST(EvalExtras, SingularityFlagsOnlyWhereTheSceneCanHaveThem) {
  const auto json = [](const std::string& name) {
    const Scene scene = loadScene(name);
    QuantitySet q(scene);
    std::vector<double> values;
    q.evaluate(scene.model.start_time, values);
    std::string out;
    q.appendJson(out, values, true);
    return YAML::Load(out);
  };
  EXPECT_FALSE(json("one_link")["singularities"]);
  EXPECT_TRUE(json("two_link")["singularities"]["arm"]["Q"]["near_singular"]);
  EXPECT_TRUE(json("four_bar")["singularities"]["loop_toggle"]["sigma_min"]);
  // euler_zxz starts at theta = 0: gimbal lock.
  EXPECT_TRUE(json("euler_zxz")["singularities"]["gimbal_lock"]["B"]["near"].as<bool>());
}

TEST(EvalExtras, QuadrotorThrustsAreTheCappedOnesTheyFlyWith) {
  // quadrotor_flip caps each rotor at 2.5 N: during the turn some rotor is at the cap, none
  // above it or below 0, and thrust and torque are those the four thrusts make.
  const Scene scene = loadScene("quadrotor_flip");
  const QuadrotorBody& b = scene.model.quadrotors.at(0).body;
  QuantitySet q(scene);
  std::vector<double> values;
  double most = 0.0;
  for (double t = 1.0; t <= 1.5; t += 0.01) {
    q.evaluate(t, values);
    RotorThrusts f;
    for (int k = 0; k < 4; ++k) f(k) = at(q, values, "quadrotors.body.f" + std::to_string(k + 1));
    EXPECT_GE(f.minCoeff(), 0.0) << t;
    EXPECT_LE(f.maxCoeff(), 2.5) << t;
    most = std::max(most, f.maxCoeff());
    const ThrustAndMoment u = mix(b, f);
    EXPECT_EQ(at(q, values, "quadrotors.body.thrust"), u.u1);
    EXPECT_EQ(vec(q, values, "quadrotors.body.torque"), u.u2);
  }
  EXPECT_EQ(most, 2.5);
}

}  // namespace
}  // namespace kinviz
