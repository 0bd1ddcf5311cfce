// The Euler-rate matrix of a three-angle joint from the joint's nodes against the closed forms
// of kinematics/spatial/euler (z-x-z and z-y-x, in I and in B), E(q) qd against the angular
// velocity of the forward kinematics, its inverse, and gimbal lock.
#include "kinematics/algorithm/euler_rates.hpp"

#include <gtest/gtest.h>

#include <random>

#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/spatial/euler.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

Eigen::Vector3d unit(Axis a) {
  return Eigen::Vector3d::Unit(a == Axis::X ? 0 : a == Axis::Y ? 1 : 2);
}

// Frame B on I through three revolute nodes about the sequence's axes (intrinsic).
Model threeAngleJoint(const EulerSequence& seq) {
  Model m;
  m.coordinates.resize(3);
  for (int k = 0; k < 3; ++k) {
    Node n;
    n.joint = AxisJoint::Revolute;
    n.axis = unit(seq.axes[std::size_t(k)]);
    n.coordinate = k;
    n.parent = k - 1;
    n.is_frame = k == 2;
    m.nodes.push_back(n);
    m.coordinates[std::size_t(k)].name = "q" + std::to_string(k + 1);
  }
  m.frames.push_back({"I", "I", -1, -1, JointType::Fixed});
  m.frames.push_back({"B", "B", 2, 0, JointType::Spherical});
  return m;
}

TEST(JointEulerRates, MatchesTheClosedFormsAndGivesOmega) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (const EulerSequence& seq : {kEulerZxz, kTaitBryanZyx}) {
    const Model m = threeAngleJoint(seq);
    const std::vector<EulerJoint> joints = eulerJoints(m);
    ASSERT_EQ(joints.size(), 1u);
    EXPECT_EQ(joints[0].frame, 1);
    EXPECT_EQ(joints[0].coordinates, (std::array<int, 3>{0, 1, 2}));
    Data data(m);
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::Vector3d q, qd;
      for (int k = 0; k < 3; ++k) {
        q(k) = u(rng);
        qd(k) = u(rng);
        data.q[std::size_t(k)] = {q(k), qd(k), u(rng)};
      }
      forwardKinematics(m, data);
      const JointEulerRates e = jointEulerRates(m, data, joints[0]);
      EXPECT_EIGEN_NEAR(e.E_I, eulerRateMatrix(seq, q, ExpressedIn::Inertial), 1e-12);
      EXPECT_EIGEN_NEAR(e.E_B, eulerRateMatrix(seq, q, ExpressedIn::Body), 1e-12);
      const NodeState B = frameState(m, data, 1);
      EXPECT_EIGEN_NEAR(e.E_I * qd, B.I_omega_IN, 1e-12);
      EXPECT_EIGEN_NEAR(e.E_B * qd, B.R_IN.transpose() * B.I_omega_IN, 1e-12);
      EXPECT_EIGEN_NEAR(e.I_omega_rel, B.I_omega_IN, 1e-12);
      const double expected_det =
          seq.isTaitBryan() ? std::abs(std::cos(q(1))) : std::abs(std::sin(q(1)));
      EXPECT_NEAR(std::abs(e.det), expected_det, 1e-12);
      ASSERT_TRUE(e.invertible);
      EXPECT_EIGEN_NEAR(e.E_I_inverse * e.E_I, Eigen::Matrix3d::Identity(), 1e-9);
      EXPECT_EIGEN_NEAR(e.E_B_inverse * (e.E_B * qd), qd, 1e-9);
    }
  }
}

TEST(JointEulerRates, NoInverseAtGimbalLock) {
  const Model m = threeAngleJoint(kEulerZxz);
  Data data(m);
  data.q = {{0.4, 1.0, 0.0}, {0.0, 0.5, 0.0}, {0.2, -1.0, 0.0}};  // theta = 0: z and z'' line up
  forwardKinematics(m, data);
  const JointEulerRates e = jointEulerRates(m, data, eulerJoints(m)[0]);
  EXPECT_FALSE(e.invertible);
  EXPECT_NEAR(e.det, 0.0, 1e-15);
  EXPECT_TRUE(std::isnan(e.E_I_inverse(0, 0)));
  // omega = E qd still holds: (psi' + phi') about z plus theta' about x'.
  EXPECT_EIGEN_NEAR(e.I_omega_rel, frameState(m, data, 1).I_omega_IN, 1e-14);
}

}  // namespace
}  // namespace kinviz
