// Evaluation of a model along its own motion: derivatives against finite differences in time,
// determinism of the time grids. (Jacobians, forward kinematics and loop closure have their own
// tests.)
#include "kinematics/multibody/evaluate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "kinematics/scene/scene.hpp"
#include "kinematics/spatial/so3.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/kinematic_chains.hpp"

namespace kinviz {
namespace {

using namespace test_chains;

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

}  // namespace
}  // namespace kinviz
