// A mobile base's input Jacobian and rolling constraint: the Jacobian times the inputs is the body
// twist the evaluation gives (the heading speed and turning rate of the base's frame), the
// Jacobian's columns are the exact derivatives of the closed forms, and the constraint
// -sin(theta) x' + cos(theta) y' vanishes along the whole motion.
#include "kinematics/bases/base_input_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/scene/scene.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

Scene load(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

TEST(BaseInputMap, TwistAndConstraintOfEveryBase) {
  for (const char* name : {"diff_drive", "bicycle", "ackermann"}) {
    SCOPED_TRACE(name);
    const Scene s = load(name);
    const Model& m = s.model;
    ASSERT_EQ(m.bases.size(), 1u);
    const MobileBase& b = m.bases[0];
    const int frame = m.frameIndex(b.name);
    Data d(m);
    for (const double t : {0.0, 0.7, 2.3, 4.1}) {
      evaluate(m, d, t);
      const BaseInputMap map = baseInputMap(m, d, 0);
      const NodeState f = frameState(m, d, frame);
      // The evaluation's body twist: velocity of the base's origin in its own frame, omega_z.
      const Eigen::Vector3d B_v = f.R_IN.transpose() * f.I_v_N;
      const Eigen::Vector3d twist(B_v.x(), B_v.y(), f.I_omega_IN.z());
      EXPECT_EIGEN_NEAR(map.twist, twist, 1e-12);
      EXPECT_NEAR(map.constraint_value, 0.0, 1e-12);
      EXPECT_NEAR(map.constraint.dot(Eigen::Vector3d(f.I_v_N.x(), f.I_v_N.y(), 0.0)), 0.0, 1e-12);
      // The Jacobian's columns against the closed forms' derivatives.
      if (b.kind == MobileBase::Kind::DiffDrive) {
        EXPECT_EIGEN_NEAR(map.J * map.u, twist, 1e-12);
        EXPECT_EQ(map.J(2, 1), b.wheel_radius / b.track);
      } else {
        const double v = map.u(0), delta = map.u(1), L = b.wheelbase;
        EXPECT_NEAR(map.J(2, 0), std::tan(delta) / L, 1e-15);
        EXPECT_NEAR(map.J(2, 1), v / (L * std::cos(delta) * std::cos(delta)), 1e-12);
        EXPECT_NEAR(map.J(0, 0) * v, twist.x(), 1e-12);
      }
      EXPECT_EQ(map.J.row(1), Eigen::RowVector2d::Zero());  // never sideways
    }
  }
}

}  // namespace
}  // namespace kinviz
