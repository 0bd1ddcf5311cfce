// The quadrotor's Newton-Euler dynamics: the mixing matrix and its inverse, the thrust caps, RK4
// steps against closed forms, Newton-Euler against the general spatial algorithms (ABA and RNEA
// on a free-joint body with the same inertia, the rotor wrench mapped to joint forces by the
// frame Jacobian), and the scene's quadrotor errors. The laws written in scenes and the
// examples: quadrotor_law_test.
#include "kinematics/quadrotor/quadrotor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "kinematics/dynamics/aba.hpp"
#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/multibody/jacobians.hpp"
#include "kinematics/quadrotor/quadrotor_flight.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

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

TEST(Quadrotor, ThrustsAreCappedToWhatTheRotorsGive) {
  QuadrotorBody b;
  const RotorThrusts f(-1.0, 0.5, 7.0, 3.0);
  EXPECT_EQ(capThrusts(b, f), RotorThrusts(0.0, 0.5, 7.0, 3.0));  // rotors only push
  b.max_thrust = 3.0;
  EXPECT_EQ(capThrusts(b, f), RotorThrusts(0.0, 0.5, 3.0, 3.0));
}

// Free fall and a constant spin: stepQuadrotor against the closed forms (RK4 is exact for the
// quadratic fall; the spin about a principal axis is steady).
TEST(Quadrotor, StepFallsAndSpinsAsInClosedForm) {
  QuadrotorBody b;
  QuadrotorState s;
  s.velocity = Eigen::Vector3d(1.0, 0.0, 2.0);
  s.omega = Eigen::Vector3d(0.0, 0.0, 3.0);
  const QuadrotorInput off = [](double, const QuadrotorState&) { return RotorThrusts::Zero(); };
  const double h = 0.01;
  for (int k = 0; k < 100; ++k) stepQuadrotor(b, off, k * h, h, s);
  const Eigen::Vector3d r(1.0, 0.0, 2.0 - 0.5 * 9.81);
  EXPECT_LT((s.position - r).norm(), 1e-12);
  EXPECT_LT((s.omega - Eigen::Vector3d(0, 0, 3)).norm(), 1e-12);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitZ()));
  EXPECT_LT(s.attitude.angularDistance(q), 1e-9);  // RK4's error of the rotation, O(h^4)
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
      "show: {planar: false}\nframes:\n  - {name: body, joint: {type: free}}\n  - {name: arm, "
      "joint: {type: revolute}}\n";
  const std::string in = ", thrust: \"mass*gravity\"";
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
  EXPECT_NE(error(frame + "quadrotors:\n  - {frame: body, max_thrust: 0" + in + "}\n")
                .find("must be positive"),
            std::string::npos);
  EXPECT_NE(error(frame + "quadrotors:\n  - {frame: body}\n").find("needs its inputs"),
            std::string::npos);
  EXPECT_NE(
      error(frame + "quadrotors:\n  - {frame: body, torque: [0, 0, 0]}\n").find("needs its inputs"),
      std::string::npos);
  EXPECT_NE(error(frame + "quadrotors:\n  - {frame: body, rotors: [1, 1, 1, 1]" + in + "}\n")
                .find("not both"),
            std::string::npos);
  EXPECT_NE(
      error(frame + "quadrotors:\n  - {frame: body, rotors: [1, 1, 1]}\n").find("list of 4 values"),
      std::string::npos);
  EXPECT_NE(
      error(frame + "quadrotors:\n  - {frame: body, control: {}}\n").find("written in the scene"),
      std::string::npos);
  EXPECT_EQ(error(frame + "quadrotors:\n  - {frame: body" + in + "}\n"), "no error");
  // In a planar scene gravity would be along -y: the quadrotor's place, and what to write.
  EXPECT_EQ(
      error(frame.substr(frame.find("frames:")) + "quadrotors:\n  - {frame: body" + in + "}\n"),
      "q.yaml:5:5: a quadrotor needs a spatial scene (show: {planar: false}); in a planar "
      "scene gravity points along -y");
}

}  // namespace
}  // namespace kinviz
