// The quadrotor's Newton-Euler dynamics and controller: the mixing matrix and its inverse, the
// hover equilibrium (thrusts summing to m g, the state unchanged to 1e-12 over a long flight),
// the position step settling, the flip turning the body once and recovering, and Newton-Euler
// against the general spatial algorithms (ABA and RNEA on a free-joint body with the same
// inertia, the rotor wrench mapped to joint forces by the frame Jacobian).
#include "kinematics/quadrotor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "kinematics/aba.hpp"
#include "kinematics/dynamics_data.hpp"
#include "kinematics/evaluate.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/quadrotor_flight.hpp"
#include "kinematics/rnea.hpp"
#include "kinematics/scene.hpp"

namespace kinviz {
namespace {

Scene load(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

TEST(Quadrotor, MixingAndItsInverse) {
  QuadrotorBody b;
  const RotorThrusts f(1.0, 2.0, 3.5, 0.25);
  const ThrustAndMoment u = mix(b, f);
  EXPECT_DOUBLE_EQ(u.u1, 6.75);
  EXPECT_NEAR(u.u2.x(), b.arm * (2.0 - 0.25), 1e-15);
  EXPECT_NEAR(u.u2.y(), b.arm * (3.5 - 1.0), 1e-15);
  EXPECT_NEAR(u.u2.z(), b.drag * (1.0 - 2.0 + 3.5 - 0.25), 1e-15);
  EXPECT_LT((unmix(b, u) - f).norm(), 1e-14);
}

TEST(Quadrotor, HoverIsAnEquilibriumWithThrustsSummingToWeight) {
  const Scene s = load("quadrotor_hover");
  const Model& m = s.model;
  ASSERT_EQ(m.quadrotors.size(), 1u);
  const QuadrotorSpec& q = m.quadrotors[0];
  const double weight = q.body.mass * q.body.gravity.norm();
  const RotorThrusts f = q.control.thrusts(q.body, 0.0, q.initial);
  EXPECT_NEAR(f.sum(), weight, 1e-12);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(f(i), weight / 4, 1e-12);
  const QuadrotorAccelerations a = quadrotorAccelerations(q.body, q.initial, f);
  EXPECT_LT(a.acceleration.norm(), 1e-12);
  EXPECT_LT(a.omega_dot.norm(), 1e-12);
  // Over a long flight the state stays at hover, and so do the coordinates.
  Data data(m);
  for (const double t : {1.0, 10.0, 60.0}) {
    evaluate(m, data, t);
    const QuadrotorState st = quadrotorState(m, data, 0, t);
    EXPECT_LT((st.position - q.initial.position).norm(), 1e-12) << t;
    EXPECT_LT(st.velocity.norm(), 1e-12) << t;
    EXPECT_LT(st.omega.norm(), 1e-12) << t;
    EXPECT_LT(st.attitude.angularDistance(q.initial.attitude), 1e-12) << t;
    EXPECT_NEAR(data.quadrotors[0].thrust.sum(), weight, 1e-12) << t;
    EXPECT_NEAR(data.q[2].v, 1.0, 1e-12);  // z
  }
}

TEST(Quadrotor, PositionStepSettles) {
  const Scene s = load("quadrotor_step");
  const Model& m = s.model;
  Data data(m);
  const Eigen::Vector3d goal(1.0, 0.0, 1.5);
  double overshoot = 0.0;
  for (double t = 1.0; t <= 6.0; t += 0.05) {
    const QuadrotorState st = quadrotorState(m, data, 0, t);
    overshoot = std::max(overshoot, st.position.x() - goal.x());
  }
  const QuadrotorState end = quadrotorState(m, data, 0, 6.0);
  std::printf("step: |r - r_d| %.1e m and |v| %.1e m/s after 5 s, overshoot %.3f m\n",
              (end.position - goal).norm(), end.velocity.norm(), overshoot);
  EXPECT_LT((end.position - goal).norm(), 5e-3);  // 0.4 % of the 1.1 m step
  EXPECT_LT(end.velocity.norm(), 5e-3);
  EXPECT_LT(overshoot, 0.05);  // critically damped: (almost) no overshoot
  // Before the step it hovers.
  EXPECT_LT((quadrotorState(m, data, 0, 0.99).position - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
}

TEST(Quadrotor, FlipTurnsOnceAndRecovers) {
  const Scene s = load("quadrotor_flip");
  const Model& m = s.model;
  Data data(m);
  // Upside down half way through the flip, level again after it, back at the hover point.
  const QuadrotorState mid = quadrotorState(m, data, 0, 1.25);
  const Eigen::Matrix3d R = mid.attitude.toRotationMatrix();
  EXPECT_LT(R(2, 2), -0.9) << "z_B should point down half way through the flip";
  const QuadrotorState end = quadrotorState(m, data, 0, 5.0);
  EXPECT_GT(end.attitude.toRotationMatrix()(2, 2), 0.9999);
  EXPECT_LT((end.position - Eigen::Vector3d(0, 0, 1.5)).norm(), 0.02);
  double lowest = 10.0;
  for (double t = 1.0; t <= 5.0; t += 0.02)
    lowest = std::min(lowest, quadrotorState(m, data, 0, t).position.z());
  std::printf("flip: lowest %.3f m (from 1.5), back within %.1e m at 5 s\n", lowest,
              (end.position - Eigen::Vector3d(0, 0, 1.5)).norm());
  EXPECT_GT(lowest, 0.5);
}

// The same rigid body as a free joint of a scene: three prismatic nodes along I's axes and the
// z-y-x rotations, the inertia on the body frame.
TEST(Quadrotor, NewtonEulerAgreesWithTheSpatialAlgorithms) {
  const Scene s = parseScene(R"yaml(
frames:
  - name: body
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
    inertia: {mass: 0.5, tensor: [2.3e-3, 2.9e-3, 4.0e-3]}
show: {planar: false}
)yaml",
                             "free_body");
  const Model& m = s.model;
  QuadrotorBody b;
  b.inertia = Eigen::Vector3d(2.3e-3, 2.9e-3, 4.0e-3).asDiagonal();
  b.gravity = m.gravity;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  DynamicsData dd(m);
  Data data(m);
  const int frame = m.frameIndex("body");
  double worst_a = 0.0, worst_tau = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(6), qd(6);
    for (int i = 0; i < 6; ++i) {
      q(i) = u(rng);
      qd(i) = 2.0 * u(rng);
    }
    const RotorThrusts f(1.0 + u(rng), 1.0 + u(rng), 1.0 + u(rng), 1.0 + u(rng));
    // The state of the free body in the quadrotor's variables.
    for (int i = 0; i < 6; ++i) data.q[std::size_t(i)] = {q(i), qd(i), 0.0};
    forwardKinematics(m, data);
    const NodeState& n = data.nodes[std::size_t(m.frames[std::size_t(frame)].node)];
    QuadrotorState st;
    st.position = n.I_r_ON;
    st.velocity = n.I_v_N;
    st.attitude = Eigen::Quaterniond(n.R_IN);
    st.omega = n.R_IN.transpose() * n.I_omega_IN;
    const QuadrotorAccelerations ne = quadrotorAccelerations(b, st, f);
    // The rotor wrench in I at C as joint forces: tau = J^T (n, f).
    const ThrustAndMoment w = mix(b, f);
    Eigen::Matrix<double, 6, 1> wrench;
    wrench << n.R_IN * w.u2, n.R_IN.col(2) * w.u1;
    const Eigen::VectorXd tau = frameJacobian(m, data, frame).transpose() * wrench;
    const Eigen::VectorXd qdd = aba(m, dd, q, qd, tau);
    // Forward kinematics with ABA's accelerations against Newton-Euler's.
    for (int i = 0; i < 6; ++i) data.q[std::size_t(i)].dd = qdd(i);
    forwardKinematics(m, data);
    worst_a = std::max(worst_a, (n.I_a_N - ne.acceleration).norm());
    worst_a = std::max(worst_a, (n.R_IN.transpose() * n.I_alpha_IN - ne.omega_dot).norm());
    // And RNEA of the Newton-Euler accelerations gives the joint forces of the wrench.
    worst_tau = std::max(worst_tau, (rnea(m, dd, q, qd, qdd) - tau).norm());
  }
  EXPECT_LT(worst_a, 1e-10);
  EXPECT_LT(worst_tau, 1e-10);
}

TEST(Quadrotor, SceneErrors) {
  const auto error = [](const std::string& yaml) {
    try {
      parseScene(yaml, "q.yaml");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string frame =
      "frames:\n  - {name: body, joint: {type: free}}\n  - {name: arm, joint: {type: revolute}}\n";
  EXPECT_NE(error(frame + "quadrotors:\n  - {frame: arm}\n").find("with a free joint"),
            std::string::npos);
  EXPECT_NE(error(frame + "quadrotors:\n  - {frame: body, mas: 1}\n").find("unknown key 'mas'"),
            std::string::npos);
  EXPECT_NE(error(frame + "quadrotors:\n  - {frame: body, mass: -1}\n").find("must be positive"),
            std::string::npos);
  EXPECT_NE(error(frame + "quadrotors:\n  - {frame: body, inertia: [1, 1, 3]}\n")
                .find("triangle inequality"),
            std::string::npos);
  EXPECT_NE(error(frame + "quadrotors:\n  - {mass: 1}\n").find("needs the key 'frame'"),
            std::string::npos);
}

}  // namespace
}  // namespace kinviz
