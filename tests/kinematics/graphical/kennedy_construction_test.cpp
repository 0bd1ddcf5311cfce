// Kennedy's construction against the instant centres computed from the velocities
// (relativeIcr), on the four-bar, the slider-crank, the quick-return, the six-bar (15 centres)
// and a wheel rolling in a ring; every triple of centres collinear to 1e-9 (scaled); the
// angular velocity ratios against the kinematics.
#include "kinematics/graphical/kennedy_construction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/algorithm/icr.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/graphical/graphical_scenes.hpp"

namespace kinviz {
namespace {

using test_support::loadExample;

std::vector<int> frames(const Model& m, std::initializer_list<const char*> names) {
  std::vector<int> out;
  for (const char* n : names) out.push_back(m.frameIndex(n));
  return out;
}

/// Checks every centre and returns the number of secondary ones.
std::size_t expectConstructionMatchesKinematics(const Model& m, const Data& d,
                                                const KennedyConstruction& k) {
  const int n = int(k.bodies.size());
  double length = 1.0;
  for (const KennedyCentre& c : k.centres)
    if (!c.at_infinity) length = std::max(length, c.I_r_OC.norm());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const KennedyCentre& c = k.centre(i, j);
      EXPECT_NE(c.source, KennedyCentre::Source::Unknown) << i << " " << j;
      const Icr icr = relativeIcr(frameState(m, d, k.bodies[std::size_t(i)]),
                                  frameState(m, d, k.bodies[std::size_t(j)]));
      EXPECT_EQ(c.at_infinity, icr.at_infinity) << i << " " << j;
      if (c.at_infinity) {
        EXPECT_NEAR(std::abs(c.direction.dot(icr.direction)), 1.0, 1e-12);
      } else {
        const Eigen::Vector3d expected(icr.I_r_OC.x(), icr.I_r_OC.y(), 0.0);
        EXPECT_EIGEN_NEAR(c.I_r_OC, expected, 1e-9 * (1.0 + expected.norm())) << i << " " << j;
      }
    }
  // Kennedy's theorem: I_ij, I_ik, I_jk on one line (the determinant of their unit homogeneous
  // points vanishes).
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int l = j + 1; l < n; ++l) {
        Eigen::Matrix3d M;
        M << homogeneousCentre(k.centre(i, j), length), homogeneousCentre(k.centre(i, l), length),
            homogeneousCentre(k.centre(j, l), length);
        EXPECT_NEAR(M.determinant(), 0.0, 1e-9) << i << " " << j << " " << l;
      }
  // Each secondary centre was found from two lines of centres found before it.
  for (std::size_t s = 0; s < k.order.size(); ++s) {
    const auto [i, j] = k.order[s];
    const KennedyCentre& c = k.centre(i, j);
    EXPECT_EQ(c.step, int(s));
    for (const int via : {c.k, c.l})
      for (const int end : {i, j}) {
        const KennedyCentre& e = k.centre(end, via);
        EXPECT_TRUE(e.source != KennedyCentre::Source::Kennedy || e.step < c.step);
      }
  }
  // omega_j / omega_i from the centres equals the kinematics' ratio.
  const double w1 = frameState(m, d, k.bodies[1]).I_omega_IN.z();
  for (int j = 2; j < n; ++j) {
    const double wj = frameState(m, d, k.bodies[std::size_t(j)]).I_omega_IN.z();
    if (std::abs(w1) < 1e-9) continue;
    EXPECT_NEAR(angularVelocityRatio(k, 1, j), wj / w1, 1e-9 * (1.0 + std::abs(wj / w1))) << j;
  }
  return k.order.size();
}

TEST(KennedyConstruction, FourBarFindsTheTwoSecondaryCentres) {
  const Scene s = loadExample("four_bar");
  const Model& m = s.model;
  Data d(m);
  const std::vector<int> b = frames(m, {"I", "crank", "coupler", "rocker"});
  for (double t = 0.0; t < 5.2; t += 0.31) {
    evaluate(m, d, t);
    const KennedyConstruction k = kennedyConstruction(m, d, b);
    EXPECT_EQ(expectConstructionMatchesKinematics(m, d, k), 2u);
    // The primary centres are the pins A, B, C, D.
    EXPECT_EQ(k.centre(0, 1).source, KennedyCentre::Source::Pin);
    EXPECT_EIGEN_NEAR(k.centre(0, 1).I_r_OC, Eigen::Vector3d::Zero(), 1e-15);
    EXPECT_EIGEN_NEAR(k.centre(0, 3).I_r_OC, Eigen::Vector3d(1, 0, 0), 1e-15);
    EXPECT_EQ(k.centre(2, 3).source, KennedyCentre::Source::Pin);
    // I_13 (ground-coupler) from I_12-I_23 and I_14-I_43.
    const KennedyCentre& c13 = k.centre(0, 2);
    EXPECT_EQ(c13.source, KennedyCentre::Source::Kennedy);
    EXPECT_TRUE((c13.k == 1 && c13.l == 3) || (c13.k == 3 && c13.l == 1));
  }
}

TEST(KennedyConstruction, SliderCrankHasItsSliderCentreAtInfinity) {
  const Scene s = loadExample("slider_crank");
  const Model& m = s.model;
  Data d(m);
  for (double t = 0.1; t < 3.0; t += 0.27) {
    evaluate(m, d, t);
    const KennedyConstruction k =
        kennedyConstruction(m, d, frames(m, {"I", "crank", "rod", "slider"}));
    EXPECT_EQ(expectConstructionMatchesKinematics(m, d, k), 2u);
    const KennedyCentre& c = k.centre(0, 3);
    EXPECT_EQ(c.source, KennedyCentre::Source::Slider);
    ASSERT_TRUE(c.at_infinity);
    EXPECT_EIGEN_NEAR(c.direction, Eigen::Vector3d(0, 1, 0), 1e-15);
  }
}

TEST(KennedyConstruction, QuickReturnFindsTheLeverCentres) {
  const Scene s = loadExample("quick_return");
  const Model& m = s.model;
  Data d(m);
  for (double t = 0.05; t < 4.1; t += 0.23) {
    evaluate(m, d, t);
    const KennedyConstruction k =
        kennedyConstruction(m, d, frames(m, {"I", "crank", "block", "lever"}));
    EXPECT_EQ(expectConstructionMatchesKinematics(m, d, k), 2u);
    EXPECT_TRUE(k.centre(2, 3).at_infinity);  // the block slides on the lever
  }
}

TEST(KennedyConstruction, SixBarFindsAllFifteenCentres) {
  const Scene s = loadExample("six_bar");
  const Model& m = s.model;
  Data d(m);
  const std::vector<int> b = frames(m, {"I", "crank", "coupler", "rocker", "link5", "output"});
  for (double t = 0.0; t < 5.2; t += 0.41) {
    evaluate(m, d, t);
    const KennedyConstruction k = kennedyConstruction(m, d, b);
    ASSERT_EQ(k.centres.size(), 15u);
    EXPECT_EQ(expectConstructionMatchesKinematics(m, d, k), 8u);  // 7 pins, 8 by Kennedy
  }
}

TEST(KennedyConstruction, RollingContactIsAPrimaryCentre) {
  // The wheel rolling inside the ring: its centre with the ground is the point of contact.
  const Scene s = loadExample("wheel_in_ring");
  const Model& m = s.model;
  Data d(m);
  for (double t = 0.1; t < 2.0; t += 0.3) {
    evaluate(m, d, t);
    const KennedyConstruction k = kennedyConstruction(m, d, frames(m, {"I", "W"}));
    ASSERT_EQ(k.centres.size(), 1u);
    EXPECT_EQ(k.centre(0, 1).source, KennedyCentre::Source::Rolling);
    expectConstructionMatchesKinematics(m, d, k);
    // On the ring, radius R = 1.2.
    EXPECT_NEAR(k.centre(0, 1).I_r_OC.norm(), 1.2, 1e-12);
  }
}

}  // namespace
}  // namespace kinviz
