// Mobile bases: constant inputs exactly (a circular arc at any time), time-varying inputs by RK4
// within the documented limit, and a clear error beyond it.
#include "kinematics/bases/mobile_bases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

Scene base(const std::string& left, const std::string& right) {
  return parseScene(
      "name: x\n"
      "frames:\n"
      "  - name: robot\n"
      "    joint: {type: diff_drive, wheel_radius: 0.1, track: 0.5, left: \"" +
          left + "\", right: \"" + right + "\", initial: [0.2, -0.1, 0.3]}\n",
      "test.yaml");
}

TEST(MobileBases, ConstantRatesStayOnTheirExactCircle) {
  // v = 0.1 (6 + 9) / 2 = 0.75 m/s, omega = 0.1 (9 - 6) / 0.5 = 0.6 rad/s: a circle of radius
  // v / omega = 1.25 m about the centre left of the start heading.
  const Scene s = base("6", "9");
  const Model& m = s.model;
  const double v = 0.75, w = 0.6, R = v / w, th0 = 0.3;
  const Eigen::Vector2d centre(0.2 - R * std::sin(th0), -0.1 + R * std::cos(th0));
  Data d(m);
  for (const double t : {0.0, 1.0, 1000.0, 1e6, -1e6, 1e12}) {
    evaluate(m, d, t);
    const Eigen::Vector2d p(d.q[0].v, d.q[1].v);
    const double radius_error = std::abs((p - centre).norm() - R);
    EXPECT_LE(radius_error, 1e-15 * std::max(1.0, std::abs(w * t))) << "t = " << t;
    EXPECT_NEAR(std::remainder(d.q[2].v - (th0 + w * t), 2 * M_PI), 0.0,
                1e-15 * std::max(1.0, std::abs(w * t)));
    // Rates from the inputs: v along the heading, omega.
    EXPECT_NEAR(d.q[0].d, v * std::cos(d.q[2].v), 1e-15);
    EXPECT_NEAR(d.q[1].d, v * std::sin(d.q[2].v), 1e-15);
    EXPECT_DOUBLE_EQ(d.q[2].d, w);
  }
  // At t = 1000 s the exact position, to rounding.
  evaluate(m, d, 1000.0);
  const double th = th0 + w * 1000.0;
  EXPECT_NEAR(d.q[0].v, centre.x() + R * std::sin(th), 1e-12);
  EXPECT_NEAR(d.q[1].v, centre.y() - R * std::cos(th), 1e-12);
}

TEST(MobileBases, StraightLineWhenBothWheelsTurnAlike) {
  const Scene s = base("4", "4");
  Data d(s.model);
  evaluate(s.model, d, 10.0);
  EXPECT_DOUBLE_EQ(d.q[0].v, 0.2 + 0.4 * 10.0 * std::cos(0.3));
  EXPECT_DOUBLE_EQ(d.q[1].v, -0.1 + 0.4 * 10.0 * std::sin(0.3));
  EXPECT_EQ(d.q[2].v, 0.3);
}

TEST(MobileBases, TimeVaryingInputsHaveALimitWithAClearError) {
  const Scene s = base("6 + 2*sin(0.6*t)", "9");
  const Model& m = s.model;
  const double limit = double(kMaxIntegrationSteps) * m.integration_step;
  for (const double t : {limit + 1.0, 1e6, 1e308, -1e20, -limit - 1.0}) {
    Data d(m);
    try {
      evaluate(m, d, t);
      ADD_FAILURE() << "no EvaluationError at t = " << t;
    } catch (const EvaluationError& e) {
      EXPECT_EQ(e.line(), 4) << e.what();
      EXPECT_EQ(e.column(), 12) << e.what();
      EXPECT_NE(e.message().find("mobile base 'robot' cannot be evaluated at t = "),
                std::string::npos)
          << e.what();
      EXPECT_NE(e.message().find("docs/limits.md"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace kinviz
