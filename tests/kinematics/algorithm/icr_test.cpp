// Instantaneous centres of rotation, screw axes and centrodes against constructed motions.
#include "kinematics/algorithm/icr.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "kinematics/scene/scene.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

Eigen::Vector3d randomVector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

TEST(Icr, PlanarIcrOfRotationAboutAKnownPoint) {
  std::mt19937 rng(5);
  for (int k = 0; k < 100; ++k) {
    Eigen::Vector3d C = randomVector(rng, 3.0), P = randomVector(rng, 3.0);
    C.z() = P.z();
    const double w = k == 0 ? 1e-6 : std::uniform_real_distribution<double>(-5, 5)(rng);
    const Eigen::Vector3d omega(0, 0, w);
    const Eigen::Vector3d v_P = omega.cross(P - C);  // a body turning about C
    const Icr icr = planarIcr(P, v_P, omega);
    ASSERT_FALSE(icr.at_infinity);
    EXPECT_EIGEN_NEAR(icr.I_r_OC, C, 1e-9 * std::max(1.0, C.norm()));
  }
}

TEST(Icr, PureTranslationIsAtInfinityPerpendicularToVelocity) {
  const Icr icr =
      planarIcr(Eigen::Vector3d(1, 2, 0), Eigen::Vector3d(3, 4, 0), Eigen::Vector3d::Zero());
  EXPECT_TRUE(icr.at_infinity);
  EXPECT_EIGEN_NEAR(icr.direction, Eigen::Vector3d(-0.8, 0.6, 0), 1e-15);
  EXPECT_FALSE(icr.at_rest);
  // At rest: reported as such, neither at infinity nor anywhere.
  const Icr rest =
      planarIcr(Eigen::Vector3d(0.5, 0.2, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_TRUE(rest.at_rest);
  EXPECT_FALSE(rest.at_infinity);
  // The cut-off is relative: an ICR 1e12 scene scales away counts as translation ...
  const Eigen::Vector3d P(1, 2, 0), v(3, 4, 0);
  const double scale = P.norm() + 1.0;
  EXPECT_TRUE(planarIcr(P, v, Eigen::Vector3d(0, 0, 0.9e-12 * v.norm() / scale)).at_infinity);
  EXPECT_FALSE(planarIcr(P, v, Eigen::Vector3d(0, 0, 1.1e-12 * v.norm() / scale)).at_infinity);
}

TEST(Icr, SlowRotationAboutAPivotHasItsIcrAtThePivot) {
  // A link pivoted at (0.5, 0.2) turning at 5e-10 rad/s: its tip at (1.5, 0.2) moves with
  // v = omega x (tip - pivot); the ICR is the pivot, however slow the turn.
  const Eigen::Vector3d pivot(0.5, 0.2, 0), tip(1.5, 0.2, 0);
  for (const double w : {5e-10, 1e-15, 3.0}) {
    const Eigen::Vector3d omega(0, 0, w);
    const Icr icr = planarIcr(tip, omega.cross(tip - pivot), omega);
    ASSERT_FALSE(icr.at_infinity) << w;
    ASSERT_FALSE(icr.at_rest) << w;
    EXPECT_EIGEN_NEAR(icr.I_r_OC, pivot, 1e-15);
    // From the pivot itself (v = 0): the pivot.
    const Icr at_pivot = planarIcr(pivot, Eigen::Vector3d::Zero(), omega);
    ASSERT_FALSE(at_pivot.at_infinity || at_pivot.at_rest) << w;
    EXPECT_EIGEN_NEAR(at_pivot.I_r_OC, pivot, 0.0);
  }
}

TEST(Icr, RelativeIcrIsWhereBothVelocitiesAgree) {
  std::mt19937 rng(9);
  for (int k = 0; k < 50; ++k) {
    NodeState i, j;
    i.I_r_ON = randomVector(rng, 2.0);
    j.I_r_ON = randomVector(rng, 2.0);
    i.I_r_ON.z() = j.I_r_ON.z() = 0;
    i.I_v_N = randomVector(rng, 2.0);
    j.I_v_N = randomVector(rng, 2.0);
    i.I_v_N.z() = j.I_v_N.z() = 0;
    i.I_omega_IN = Eigen::Vector3d(0, 0, std::uniform_real_distribution<double>(-3, 3)(rng));
    j.I_omega_IN = Eigen::Vector3d(0, 0, std::uniform_real_distribution<double>(-3, 3)(rng));
    const Icr c = relativeIcr(i, j);
    ASSERT_FALSE(c.at_infinity);
    const Eigen::Vector3d v_i = i.I_v_N + i.I_omega_IN.cross(c.I_r_OC - i.I_r_ON);
    const Eigen::Vector3d v_j = j.I_v_N + j.I_omega_IN.cross(c.I_r_OC - j.I_r_ON);
    EXPECT_EIGEN_NEAR(v_i, v_j, 1e-9 * std::max(1.0, c.I_r_OC.norm()));
    // Relative to the inertial frame it is the ordinary ICR.
    EXPECT_EIGEN_NEAR(relativeIcr(NodeState{}, j).I_r_OC, planarIcr(j).I_r_OC, 1e-12);
  }
}

TEST(Icr, ScrewAxisOfAConstructedScrewMotion) {
  std::mt19937 rng(13);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d A = randomVector(rng, 2.0);
    const Eigen::Vector3d u = randomVector(rng, 1.0).normalized();
    const double w = std::uniform_real_distribution<double>(0.1, 4)(rng);
    const double h = std::uniform_real_distribution<double>(-1, 1)(rng);
    NodeState s;
    s.I_r_ON = randomVector(rng, 2.0);
    s.I_omega_IN = w * u;
    s.I_v_N = s.I_omega_IN.cross(s.I_r_ON - A) + h * s.I_omega_IN;
    const ScrewAxis ax = screwAxis(s);
    ASSERT_FALSE(ax.pure_translation);
    EXPECT_NEAR(ax.angular_speed, w, 1e-12);
    EXPECT_EIGEN_NEAR(ax.direction, u, 1e-12);
    EXPECT_NEAR(ax.pitch, h, 1e-12);
    // The point lies on the axis through A along u, and it is the foot of the perpendicular
    // from the origin N of the frame.
    EXPECT_LT((ax.I_r_OA - A).cross(u).norm(), 1e-10);
    EXPECT_NEAR((ax.I_r_OA - s.I_r_ON).dot(u), 0.0, 1e-10);
  }
  NodeState sliding;
  sliding.I_v_N = Eigen::Vector3d(0, 0, 2);
  const ScrewAxis t = screwAxis(sliding);
  EXPECT_TRUE(t.pure_translation);
  EXPECT_FALSE(t.at_rest);
  EXPECT_EIGEN_NEAR(t.direction, Eigen::Vector3d::UnitZ(), 0.0);
  // A slow turn is still a screw motion; no motion at all is rest, not a translation.
  NodeState slow;
  slow.I_omega_IN = Eigen::Vector3d(0, 0, 5e-10);
  EXPECT_FALSE(screwAxis(slow).pure_translation);
  EXPECT_FALSE(screwAxis(slow).at_rest);
  const ScrewAxis rest = screwAxis(NodeState{});
  EXPECT_TRUE(rest.at_rest);
  EXPECT_FALSE(rest.pure_translation);
}

TEST(Icr, RollingWheelCentrodesAreGroundLineAndRim) {
  const Scene s =
      loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/rolling_wheel.yaml");
  const double r = s.parameters.at("r");
  const int W = s.model.frameIndex("W");
  std::vector<double> times;
  for (int k = 0; k <= 50; ++k) times.push_back(0.1 * k);
  Data data(s.model);
  const Centrodes c = sampleCentrodes(s.model, data, W, 0, times);
  ASSERT_EQ(c.times.size(), times.size());
  for (std::size_t k = 0; k < c.times.size(); ++k) {
    // Fixed centrode: the ground line y = 0, at the centre's x = r w t.
    EXPECT_EIGEN_NEAR(c.fixed[k], Eigen::Vector3d(r * 1.6 * c.times[k], 0, 0), 1e-9);
    // Moving centrode: the rim, radius r about the wheel's centre.
    EXPECT_NEAR(c.moving[k].head<2>().norm(), r, 1e-9);
    EXPECT_NEAR(c.moving[k].z(), 0.0, 1e-12);
  }
}

TEST(Icr, FourBarCouplerCentrodesSkipTranslationAndRelativeFrames) {
  // The coupler relative to the crank turns about the joint B: both centrodes are the point B.
  const Scene s = loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/four_bar.yaml");
  const double a = s.parameters.at("a");
  const int crank = s.model.frameIndex("crank"), coupler = s.model.frameIndex("coupler");
  Data data(s.model);
  const Centrodes c = sampleCentrodes(s.model, data, coupler, crank, {0.2, 1.0, 2.5, 4.0});
  ASSERT_EQ(c.times.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EIGEN_NEAR(c.fixed[k], Eigen::Vector3d(a, 0, 0), 1e-9);
    EXPECT_EIGEN_NEAR(c.moving[k], Eigen::Vector3d::Zero(), 1e-9);
  }
}

}  // namespace
}  // namespace kinviz
