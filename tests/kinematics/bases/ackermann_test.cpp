// Ackermann steering: both front wheel angles from the geometry (tan delta = L / (R -+ w/2)),
// the Ackermann relation, the ICR on the rear axle line, every wheel's velocity perpendicular
// to the line from the ICR to it and along the wheel, exact rates, and the scene errors.
#include "kinematics/bases/ackermann.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/algorithm/icr.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

constexpr double kL = 2.5, kW = 1.5, kR = 0.3;

TEST(Ackermann, FrontWheelAnglesFromTheGeometry) {
  for (const double delta : {0.05, 0.3, 0.6, 1.0, 1.3, -0.4, -1.2}) {
    const AckermannMotion m = ackermannMotion(kL, kW, kR, Jet::constant(1.0), Jet::constant(delta));
    const double R = kL / std::tan(delta);  // signed, positive: turning left
    EXPECT_NEAR(std::tan(m.steer_left.v), kL / (R - kW / 2), 1e-12) << delta;
    EXPECT_NEAR(std::tan(m.steer_right.v), kL / (R + kW / 2), 1e-12) << delta;
    // cot(delta_outer) - cot(delta_inner) = w / L (left is the inner wheel of a left turn).
    const double inner = delta > 0 ? m.steer_left.v : m.steer_right.v;
    const double outer = delta > 0 ? m.steer_right.v : m.steer_left.v;
    EXPECT_NEAR(1 / std::tan(outer) - 1 / std::tan(inner), kW / kL * (delta > 0 ? 1 : -1), 1e-12);
    EXPECT_GT(std::abs(inner), std::abs(delta));
    EXPECT_LT(std::abs(outer), std::abs(delta));
  }
  const AckermannMotion straight =
      ackermannMotion(kL, kW, kR, Jet::constant(2.0), Jet::constant(0.0));
  EXPECT_EQ(straight.steer_left.v, 0.0);
  EXPECT_EQ(straight.steer_right.v, 0.0);
  EXPECT_EQ(straight.omega.v, 0.0);
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(straight.wheel_rate[i].v, 2.0 / kR);
}

TEST(Ackermann, RatesOfTheAnglesAreExact) {
  // Steering delta(t) = 0.5 sin(t), speed v(t) = 1 + t: the jets against central differences
  // of the closed forms (a test oracle only).
  const auto angle = [](double t, double sign) {
    const double d = 0.5 * std::sin(t);
    return std::atan(kL / (kL / std::tan(d) - sign * kW / 2));
  };
  for (const double t : {0.3, 1.1, 2.0}) {
    const Jet delta{0.5 * std::sin(t), 0.5 * std::cos(t), -0.5 * std::sin(t)};
    const AckermannMotion m = ackermannMotion(kL, kW, kR, Jet{1 + t, 1.0, 0.0}, delta);
    const double h = 1e-4;
    for (const double sign : {1.0, -1.0}) {
      const Jet& a = sign > 0 ? m.steer_left : m.steer_right;
      EXPECT_NEAR(a.v, angle(t, sign), 1e-12);
      EXPECT_NEAR(a.d, (angle(t + h, sign) - angle(t - h, sign)) / (2 * h), 1e-7);
      EXPECT_NEAR(a.dd, (angle(t + h, sign) - 2 * angle(t, sign) + angle(t - h, sign)) / (h * h),
                  1e-5);
    }
    EXPECT_NEAR(m.omega.v, (1 + t) * std::tan(delta.v) / kL, 1e-15);
  }
}

// A car: base `car` with the four wheel centres RL, RR, FL, FR as points and the steered front
// wheels FLs, FRs following steer_left and steer_right.
Scene car(const std::string& speed, const std::string& steering) {
  return parseScene(
      "name: x\n"
      "parameters: {L: 2.5, w: 1.5, r: 0.3}\n"
      "frames:\n"
      "  - name: car\n"
      "    joint: {type: ackermann, wheel_radius: r, wheelbase: L, track: w, speed: \"" +
          speed + "\", steering: \"" + steering +
          "\", initial: [0.5, -0.2, 0.4]}\n"
          "  - {name: FLs, parent: car, position: [L, w/2, 0], joint: {type: revolute, axis: z, "
          "motion: {follow: car.steer_left}}}\n"
          "  - {name: FRs, parent: car, position: [L, -w/2, 0], joint: {type: revolute, axis: "
          "z, motion: {follow: car.steer_right}}}\n"
          "points:\n"
          "  - {name: RL, frame: car, position: [0, w/2, 0]}\n"
          "  - {name: RR, frame: car, position: [0, -w/2, 0]}\n"
          "  - {name: FL, frame: FLs}\n"
          "  - {name: FR, frame: FRs}\n",
      "test.yaml");
}

TEST(Ackermann, IcrOnTheRearAxleLineAndNoWheelSlips) {
  for (const auto& [speed, steering] : {std::pair<std::string, std::string>{"1.5", "0.35"},
                                        {"1.5", "-0.6"},
                                        {"1 + 0.5*sin(t)", "0.5*sin(0.8*t)"}}) {
    const Scene s = car(speed, steering);
    const Model& m = s.model;
    Data data(m);
    for (const double t : {0.5, 1.7, 3.0}) {
      evaluate(m, data, t);
      const NodeState c = frameState(m, data, m.frameIndex("car"));
      const Icr icr = planarIcr(c);
      ASSERT_FALSE(icr.at_infinity || icr.at_rest);
      // On the rear axle line: in the car's coordinates x = 0, y = L / tan(delta).
      const Eigen::Vector3d B_icr = c.R_IN.transpose() * (icr.I_r_OC - c.I_r_ON);
      const double delta =
          data.q[m.coordinateIndex("car.x")].v * 0.0 + Expression::parse(steering).value(t);
      EXPECT_NEAR(B_icr.x(), 0.0, 1e-12) << steering << " t = " << t;
      EXPECT_NEAR(B_icr.y(), kL / std::tan(delta), 1e-11) << steering << " t = " << t;
      for (const char* wheel : {"RL", "RR", "FL", "FR"}) {
        const int p = m.pointIndex(wheel);
        const PointState ps = pointState(m, data, p);
        // Perpendicular to the line from the ICR, and along the wheel's own x axis.
        EXPECT_NEAR(ps.I_v_P.dot(ps.I_r_OP - icr.I_r_OC), 0.0, 1e-12) << wheel;
        const NodeState f = frameState(m, data, m.points[p].frame);
        const Eigen::Vector3d side = f.R_IN.col(1);
        EXPECT_NEAR(ps.I_v_P.dot(side), 0.0, 1e-12) << wheel << " slips sideways";
      }
    }
  }
}

TEST(Ackermann, WheelsRollWithoutSlippingAndConstantInputsAreExact) {
  // Constant inputs: a circle of radius R = L / tan(delta) about the ICR; each wheel turns at
  // its centre's speed over r (the speed is |omega| times the distance to the ICR).
  const Scene s = car("1.5", "0.35");
  const Model& m = s.model;
  Data data(m);
  const double omega = 1.5 * std::tan(0.35) / kL, R = kL / std::tan(0.35);
  const Eigen::Vector3d start(0.5, -0.2, 0.0);
  const Eigen::Vector3d centre = start + R * Eigen::Vector3d(-std::sin(0.4), std::cos(0.4), 0);
  const char* wheels[4] = {"rear_left_wheel", "rear_right_wheel", "front_left_wheel",
                           "front_right_wheel"};
  const char* points[4] = {"RL", "RR", "FL", "FR"};
  for (const double t : {0.0, 2.0, 100.0}) {
    evaluate(m, data, t);
    const NodeState c = frameState(m, data, m.frameIndex("car"));
    EXPECT_NEAR((c.I_r_ON - centre).norm(), R, 1e-12) << t;
    EXPECT_NEAR(data.q[m.coordinateIndex("car.theta")].v, 0.4 + omega * t, 1e-12);
    for (int i = 0; i < 4; ++i) {
      const PointState ps = pointState(m, data, m.pointIndex(points[i]));
      EXPECT_NEAR(ps.I_v_P.norm(), std::abs(omega) * (ps.I_r_OP - centre).norm(), 1e-12);
      // The wheel's spin signal: rate * r = speed; angle = rate * t (constant rates).
      const Scene followed = parseScene(
          "parameters: {L: 2.5, w: 1.5, r: 0.3}\n"
          "frames:\n"
          "  - {name: car, joint: {type: ackermann, wheel_radius: r, wheelbase: L, track: w, "
          "speed: 1.5, steering: 0.35}}\n"
          "  - {name: spin, parent: car, joint: {type: revolute, axis: y, motion: {follow: "
          "car." +
              std::string(wheels[i]) + "}}}\n",
          "test.yaml");
      Data fd(followed.model);
      evaluate(followed.model, fd, t);
      const Jet q = fd.q[followed.model.coordinateIndex("spin.angle")];
      EXPECT_NEAR(q.d * kR, ps.I_v_P.norm(), 1e-12) << points[i];
      EXPECT_NEAR(q.v, q.d * t, 1e-12) << points[i];
    }
  }
}

void expectError(const std::string& joint, int column, const std::string& message) {
  try {
    parseScene("frames:\n  - name: car\n    joint: {type: ackermann, " + joint + "}\n", "bad.yaml");
    ADD_FAILURE() << "no SceneError for " << joint;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(message), std::string::npos) << e.what();
  }
}

TEST(Ackermann, BadGeometryIsASceneError) {
  expectError("wheel_radius: 0.3, wheelbase: 2, track: 0, speed: 1, steering: 0", 70,
              "track must be greater than 0");
  expectError("wheel_radius: 0.3, wheelbase: -2, track: 1, speed: 1, steering: 0", 60,
              "wheelbase must be greater than 0");
  expectError("wheel_radius: 0.3, wheelbase: 2, speed: 1, steering: 0", 12,
              "needs the key 'track'");
  expectError("wheel_radius: 0.3, wheelbase: 2, track: 1, speed: 1, steering: 0, left: 1", 96,
              "unknown key 'left'");
}

TEST(Ackermann, UnknownSignalListsTheAckermannSignals) {
  try {
    parseScene(
        "frames:\n"
        "  - {name: car, joint: {type: ackermann, wheel_radius: 0.3, wheelbase: 2, track: 1, "
        "speed: 1, steering: 0}}\n"
        "  - {name: s, parent: car, joint: {type: revolute, motion: {follow: car.front_wheel}}}\n",
        "bad.yaml");
    ADD_FAILURE();
  } catch (const SceneError& e) {
    EXPECT_NE(e.message().find("front_left_wheel, front_right_wheel, steer, steer_left"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace kinviz
