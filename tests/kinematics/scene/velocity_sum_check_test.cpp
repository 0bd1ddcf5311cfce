// show velocity_sum is checked: both points fixed on the named frame, else a scene error.

#include "kinematics/scene/velocity_sum_check.hpp"

#include <gtest/gtest.h>

#include <string>

namespace kinviz {
namespace {

constexpr const char* kArm = R"(name: arm
frames:
  - {name: F1, joint: {type: revolute, axis: z, coordinate: theta1, motion: "t"}}
  - {name: F2, parent: F1, position: [1, 0, 0], joint: {type: revolute, axis: z, coordinate: theta2, motion: "2*t"}}
  - {name: S, parent: F2, joint: {type: prismatic, axis: x, coordinate: s, motion: "0.2 + 0.1*t"}}
points:
  - {name: P, frame: F1, position: [1, 0, 0]}
  - {name: M, frame: F1, position: [0.5, 0, 0]}
  - {name: Q, frame: F2, position: [1, 0, 0]}
  - {name: C, frame: S}
show:
  velocity: [P, Q]
)";

std::string errorOf(const std::string& sum) {
  try {
    parseScene(std::string(kArm) + "  velocity_sum: [" + sum + "]\n", "arm.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(VelocitySumCheck, PointsOfOneBodyPass) {
  // P is on F1 at F2's origin (the elbow): fixed on F2 too.
  EXPECT_EQ(errorOf("{point: Q, base: P, frame: F2}"), "no error");
  EXPECT_EQ(errorOf("{point: P, base: M, frame: F1}"), "no error");
}

TEST(VelocitySumCheck, ABasePointOfAnotherLinkIsAnErrorAtTheBase) {
  EXPECT_EQ(errorOf("{point: Q, base: M, frame: F2}"),
            "arm.yaml:13:35: show velocity_sum: M is not fixed on frame F2 (it moves relative to "
            "F2), so v_Q = v_M + omega_F2 x r_MQ does not hold; expected a point and a base "
            "point both fixed on F2");
}

TEST(VelocitySumCheck, APointSlidingOnTheFrameIsAnErrorAtThePoint) {
  const std::string e = errorOf("{point: C, base: Q, frame: F2}");
  EXPECT_NE(e.find("arm.yaml:13:26: show velocity_sum: C is not fixed on frame F2"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace kinviz
