// Evaluation of a model: Jacobians and accelerations against finite differences, determinism of
// the time grids, loop-closure failures.
#include "kinematics/evaluate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "kinematics/scene.hpp"
#include "kinematics/so3.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

Scene load(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

// A chain mixing every elementary joint: revolute, prismatic on a turning parent (Coriolis),
// a spherical joint about an oblique placement and a revolute about a general axis.
const char* kMixedChain = R"(
name: mixed
frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: qa, motion: "0.3*t"}
  - name: S
    parent: A
    position: [0.4, 0.1, 0.2]
    rotation: {axis: [1, 1, 0], angle: 30 deg}
    joint: {type: prismatic, axis: x, coordinate: qs, motion: "0.5*t"}
  - name: C
    parent: S
    position: [0.2, 0, 0.3]
    joint: {type: spherical, sequence: zyx, coordinates: [c1, c2, c3]}
  - name: D
    parent: C
    position: [0, 0.5, 0]
    joint: {type: revolute, axis: [1, 2, 3], coordinate: qd}
  - name: E
    parent: D
    position: [0.3, -0.2, 0.1]
    joint: {type: prismatic, axis: [0, 1, 1], coordinate: qe}
)";

Eigen::VectorXd randomVector(std::mt19937& rng, Eigen::Index n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

void setQ(Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
          const Eigen::VectorXd& qdd) {
  for (std::size_t i = 0; i < data.q.size(); ++i)
    data.q[i] = {q(Eigen::Index(i)), qd(Eigen::Index(i)), qdd(Eigen::Index(i))};
}

std::vector<Scene> jacobianScenes() {
  std::vector<Scene> out;
  out.push_back(parseScene(kMixedChain, "mixed.yaml"));
  for (const char* name : {"spatial_arm", "quadrotor", "two_link", "rolling_wheel", "euler_zxz"})
    out.push_back(load(name));
  return out;
}

TEST(Evaluate, JacobiansMatchFiniteDifferencesOfPositions) {
  std::mt19937 rng(7);
  for (const Scene& s : jacobianScenes()) {
    SCOPED_TRACE(s.name);
    const Model& m = s.model;
    const Eigen::Index n = Eigen::Index(m.coordinates.size());
    Data data(m), plus(m), minus(m);
    for (int sample = 0; sample < 20; ++sample) {
      const Eigen::VectorXd q = randomVector(rng, n, -3.0, 3.0);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      setQ(data, q, zero, zero);
      forwardKinematics(m, data);
      for (std::size_t f = 1; f < m.frames.size(); ++f) {
        const Eigen::Vector3d F_r_FP(0.3, -0.2, 0.45);
        const auto J = frameJacobian(m, data, int(f));
        const Eigen::Matrix3Xd Jp = pointJacobian(m, data, int(f), F_r_FP);
        ASSERT_EQ(J.cols(), n);
        const double h = 1e-6;
        for (Eigen::Index k = 0; k < n; ++k) {
          Eigen::VectorXd qp = q, qm = q;
          qp(k) += h;
          qm(k) -= h;
          setQ(plus, qp, zero, zero);
          setQ(minus, qm, zero, zero);
          forwardKinematics(m, plus);
          forwardKinematics(m, minus);
          const NodeState a = frameState(m, plus, int(f)), b = frameState(m, minus, int(f));
          // Angular column: vee(dR/dq R^T) from central differences.
          const Eigen::Matrix3d W =
              (a.R_IN - b.R_IN) / (2 * h) * frameState(m, data, int(f)).R_IN.transpose();
          const Eigen::Vector3d w_fd(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)),
                                     0.5 * (W(1, 0) - W(0, 1)));
          EXPECT_EIGEN_NEAR(Eigen::Vector3d(J.col(k).head<3>()), w_fd, 1e-7)
              << "frame " << m.frames[f].name << " coordinate " << k;
          EXPECT_EIGEN_NEAR(Eigen::Vector3d(J.col(k).tail<3>()),
                            Eigen::Vector3d((a.I_r_ON - b.I_r_ON) / (2 * h)), 1e-7)
              << "frame " << m.frames[f].name << " coordinate " << k;
          const Eigen::Vector3d pp = pointState(m, plus, int(f), F_r_FP).I_r_OP;
          const Eigen::Vector3d pm = pointState(m, minus, int(f), F_r_FP).I_r_OP;
          EXPECT_EIGEN_NEAR(Eigen::Vector3d(Jp.col(k)), Eigen::Vector3d((pp - pm) / (2 * h)), 1e-7)
              << "frame " << m.frames[f].name << " coordinate " << k;
        }
      }
    }
  }
}

// With q(t) = q0 + qd0 t + qdd0 t^2 / 2 set by hand, velocities are the Jacobian times qd, and
// accelerations the central differences of velocities.
TEST(Evaluate, VelocitiesAndAccelerationsFromSetCoordinates) {
  std::mt19937 rng(11);
  for (const Scene& s : jacobianScenes()) {
    SCOPED_TRACE(s.name);
    const Model& m = s.model;
    const Eigen::Index n = Eigen::Index(m.coordinates.size());
    Data data(m), plus(m), minus(m);
    for (int sample = 0; sample < 20; ++sample) {
      const Eigen::VectorXd q = randomVector(rng, n, -3.0, 3.0);
      const Eigen::VectorXd qd = randomVector(rng, n, -2.0, 2.0);
      const Eigen::VectorXd qdd = randomVector(rng, n, -2.0, 2.0);
      const double h = 1e-5;
      setQ(data, q, qd, qdd);
      setQ(plus, q + h * qd + 0.5 * h * h * qdd, qd + h * qdd, qdd);
      setQ(minus, q - h * qd + 0.5 * h * h * qdd, qd - h * qdd, qdd);
      forwardKinematics(m, data);
      forwardKinematics(m, plus);
      forwardKinematics(m, minus);
      for (std::size_t f = 1; f < m.frames.size(); ++f) {
        const int fi = int(f);
        const NodeState st = frameState(m, data, fi);
        const auto J = frameJacobian(m, data, fi);
        EXPECT_EIGEN_NEAR(Eigen::Vector3d(J.topRows<3>() * qd), st.I_omega_IN, 1e-12);
        EXPECT_EIGEN_NEAR(Eigen::Vector3d(J.bottomRows<3>() * qd), st.I_v_N, 1e-12);
        const NodeState a = frameState(m, plus, fi), b = frameState(m, minus, fi);
        EXPECT_EIGEN_NEAR(st.I_alpha_IN, Eigen::Vector3d((a.I_omega_IN - b.I_omega_IN) / (2 * h)),
                          1e-6)
            << m.frames[f].name;
        EXPECT_EIGEN_NEAR(st.I_a_N, Eigen::Vector3d((a.I_v_N - b.I_v_N) / (2 * h)), 1e-6)
            << m.frames[f].name;
        const Eigen::Vector3d F_r_FP(-0.25, 0.4, 0.1);
        const PointState p = pointState(m, data, fi, F_r_FP);
        EXPECT_EIGEN_NEAR(p.I_a_P,
                          Eigen::Vector3d((pointState(m, plus, fi, F_r_FP).I_v_P -
                                           pointState(m, minus, fi, F_r_FP).I_v_P) /
                                          (2 * h)),
                          1e-6)
            << m.frames[f].name;
      }
    }
  }
}

// Along the scene's own motion (loops, mobile bases, keyframes): velocities are the time
// derivatives of positions and accelerations those of velocities.
TEST(Evaluate, MotionDerivativesMatchFiniteDifferencesInTime) {
  for (const char* name : {"four_bar", "slider_crank", "diff_drive", "bicycle", "tait_bryan_zyx",
                           "spinning_top", "frame_transform"}) {
    SCOPED_TRACE(name);
    const Scene s = load(name);
    const Model& m = s.model;
    Data data(m), plus(m), minus(m);
    const double h = 1e-5;
    for (int k = 1; k < 8; ++k) {
      const double t = m.start_time + (m.end_time - m.start_time) * (k + 0.13) / 8.5;
      evaluate(m, data, t);
      evaluate(m, plus, t + h);
      evaluate(m, minus, t - h);
      for (std::size_t f = 1; f < m.frames.size(); ++f) {
        const int fi = int(f);
        const NodeState st = frameState(m, data, fi), a = frameState(m, plus, fi),
                        b = frameState(m, minus, fi);
        EXPECT_EIGEN_NEAR(st.I_v_N, Eigen::Vector3d((a.I_r_ON - b.I_r_ON) / (2 * h)), 1e-6)
            << m.frames[f].name << " t = " << t;
        EXPECT_EIGEN_NEAR(st.I_a_N, Eigen::Vector3d((a.I_v_N - b.I_v_N) / (2 * h)), 1e-6)
            << m.frames[f].name << " t = " << t;
        EXPECT_EIGEN_NEAR(st.I_alpha_IN, Eigen::Vector3d((a.I_omega_IN - b.I_omega_IN) / (2 * h)),
                          1e-6)
            << m.frames[f].name << " t = " << t;
        const Eigen::Matrix3d W = (a.R_IN - b.R_IN) / (2 * h) * st.R_IN.transpose();
        EXPECT_EIGEN_NEAR(st.I_omega_IN,
                          Eigen::Vector3d(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)),
                                          0.5 * (W(1, 0) - W(0, 1))),
                          1e-6)
            << m.frames[f].name << " t = " << t;
      }
    }
  }
}

// Bit-identical states whatever order the times are evaluated in.
void expectSameState(const Data& a, const Data& b, double t) {
  ASSERT_EQ(a.q.size(), b.q.size());
  for (std::size_t i = 0; i < a.q.size(); ++i) {
    EXPECT_EQ(a.q[i].v, b.q[i].v) << "coordinate " << i << " t = " << t;
    EXPECT_EQ(a.q[i].d, b.q[i].d) << "coordinate " << i << " t = " << t;
    EXPECT_EQ(a.q[i].dd, b.q[i].dd) << "coordinate " << i << " t = " << t;
  }
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    const NodeState &x = a.nodes[i], &y = b.nodes[i];
    for (int k = 0; k < 9; ++k) EXPECT_EQ(x.R_IN(k), y.R_IN(k)) << "node " << i << " t = " << t;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(x.I_r_ON(k), y.I_r_ON(k)) << "node " << i << " t = " << t;
      EXPECT_EQ(x.I_omega_IN(k), y.I_omega_IN(k)) << "node " << i << " t = " << t;
      EXPECT_EQ(x.I_alpha_IN(k), y.I_alpha_IN(k)) << "node " << i << " t = " << t;
      EXPECT_EQ(x.I_v_N(k), y.I_v_N(k)) << "node " << i << " t = " << t;
      EXPECT_EQ(x.I_a_N(k), y.I_a_N(k)) << "node " << i << " t = " << t;
    }
  }
}

TEST(Evaluate, ResultsDoNotDependOnEvaluationOrder) {
  for (const char* name : {"four_bar", "slider_crank", "diff_drive", "bicycle"}) {
    SCOPED_TRACE(name);
    const Scene s = load(name);
    const Model& m = s.model;
    // Frame times of a render: 0 .. T forwards at the scene's frame rate.
    std::vector<double> times;
    for (int k = 0; double(k) / s.fps <= m.end_time; ++k) times.push_back(double(k) / s.fps);
    std::vector<Data> forwards;
    Data running(m);
    for (double t : times) {
      evaluate(m, running, t);
      forwards.push_back(running);
    }
    // Random order with one Data.
    std::vector<std::size_t> order(times.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), std::mt19937(3));
    Data shuffled(m);
    for (std::size_t i : order) {
      evaluate(m, shuffled, times[i]);
      expectSameState(forwards[i], shuffled, times[i]);
    }
    // Backwards with one Data.
    Data backwards(m);
    for (std::size_t i = times.size(); i-- > 0;) {
      evaluate(m, backwards, times[i]);
      expectSameState(forwards[i], backwards, times[i]);
    }
    // A single late time with a fresh Data.
    Data fresh(m);
    evaluate(m, fresh, times.back());
    expectSameState(forwards.back(), fresh, times.back());
    // The same time twice in a row.
    evaluate(m, fresh, times[times.size() / 2]);
    Data again = fresh;
    evaluate(m, again, times[times.size() / 2]);
    expectSameState(fresh, again, times[times.size() / 2]);
  }
}

// A linkage with crank 0.6, coupler 0.5, rocker 0.5 and ground 1: |BD| = b + c = 1 when
// cos(theta2) = 0.3, beyond which it cannot close.
std::string shortLinkage() {
  return R"(
name: short
time: {start: 0, end: 3}
frames:
  - name: crank
    joint: {type: revolute, axis: z, coordinate: theta2, motion: "0.3 + t"}
  - name: coupler
    parent: crank
    position: [0.6, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta3, motion: {solve: 1.0}}
  - name: rocker
    position: [1.0, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta4, motion: {solve: 2.0}}
loops:
  - name: closing_loop
    a: {frame: coupler, position: [0.5, 0, 0]}
    b: {frame: rocker, position: [0.5, 0, 0]}
)";
}

TEST(Evaluate, LoopErrorNamesLoopAndTimePastTheLimit) {
  const Scene s = parseScene(shortLinkage(), "short.yaml");
  const Model& m = s.model;
  const double t_limit = std::acos(0.3) - 0.3;  // where |BD| reaches b + c
  Data data(m);
  // Inside the range it closes.
  ASSERT_NO_THROW(evaluate(m, data, 0.5 * t_limit));
  for (const double t : {t_limit + 0.2, 2.5}) {
    Data fresh(m);
    try {
      evaluate(m, fresh, t);
      ADD_FAILURE() << "no LoopError at t = " << t;
    } catch (const LoopError& e) {
      EXPECT_EQ(e.loop(), "closing_loop");
      EXPECT_GT(e.time(), t_limit - 2 * m.continuation_step);
      EXPECT_LE(e.time(), t_limit + 2 * m.continuation_step);
      const std::string what = e.what();
      EXPECT_NE(what.find("loop 'closing_loop' at t = "), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace kinviz
