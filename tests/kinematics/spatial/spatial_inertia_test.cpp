// Rigid-body inertia: the physical-input checks, momentum and kinetic energy against point
// masses, welding bodies and changing frames.
#include "kinematics/spatial/spatial_inertia.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "kinematics/multibody/node_transform.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/random_tree.hpp"

namespace kinviz {
namespace {

TEST(SpatialInertia, RejectsNonPhysicalInput) {
  const Eigen::Matrix3d E = Eigen::Matrix3d::Identity();
  EXPECT_FALSE(inertiaProblem(1.0, E));
  EXPECT_FALSE(inertiaProblem(1.0, Eigen::Matrix3d::Zero()));                // point mass
  EXPECT_FALSE(inertiaProblem(1.0, Eigen::Vector3d(0, 1, 1).asDiagonal()));  // thin rod
  EXPECT_NE(inertiaProblem(-1.0, E).value_or("").find("negative"), std::string::npos);
  Eigen::Matrix3d asym = E;
  asym(0, 1) = 0.1;
  EXPECT_NE(inertiaProblem(1.0, asym).value_or("").find("not symmetric"), std::string::npos);
  EXPECT_NE(
      inertiaProblem(1.0, Eigen::Vector3d(1, 1, 3).asDiagonal()).value_or("").find("triangle"),
      std::string::npos);
  EXPECT_NE(inertiaProblem(1.0, Eigen::Vector3d(-1, 2, 2).asDiagonal())
                .value_or("")
                .find("not positive definite"),
            std::string::npos);
  // A rotated tensor that violates the triangle inequality only in its principal axes.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  const Eigen::Matrix3d bad = R * Eigen::Vector3d(0.5, 0.6, 1.3).asDiagonal() * R.transpose();
  EXPECT_NE(inertiaProblem(1.0, bad).value_or("").find("triangle"), std::string::npos);
  EXPECT_THROW(SpatialInertia(-2.0, Eigen::Vector3d::Zero(), E), std::invalid_argument);
  EXPECT_TRUE(inertiaProblem(0.0, E));
}

// Point masses m_k at N_r_k: the momentum about N's origin is sum m_k r_k x v_k with
// v_k = v + omega x r_k.
TEST(SpatialInertia, MomentumAndEnergyOfPointMasses) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    SpatialInertia body;
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), L = Eigen::Vector3d::Zero();
    const Motion v(testing::randomVector(rng, 2.0), testing::randomVector(rng, 2.0));
    double T = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double m = 0.5 + k;
      const Eigen::Vector3d r = testing::randomVector(rng);
      body += SpatialInertia(m, r, Eigen::Matrix3d::Zero());
      const Eigen::Vector3d vk = v.linear() + v.angular().cross(r);
      p += m * vk;
      L += m * r.cross(vk);
      T += 0.5 * m * vk.squaredNorm();
    }
    const Force h = body * v;
    EXPECT_EIGEN_NEAR(h.linear(), p, 1e-12);
    EXPECT_EIGEN_NEAR(h.angular(), L, 1e-12);
    EXPECT_NEAR(body.kineticEnergy(v), T, 1e-12);
  }
}

TEST(SpatialInertia, ExpressedInParentKeepsTheMomentum) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 50; ++trial) {
    const SpatialInertia I = testing::randomInertia(rng);
    NodeTransform X;
    X.R_PN = testing::randomRotation(rng);
    X.P_r_PN = testing::randomVector(rng);
    const Motion v_N(testing::randomVector(rng), testing::randomVector(rng));
    // The same motion in P's coordinates at P's origin.
    const Eigen::Vector3d w_P = X.R_PN * v_N.angular();
    const Motion v_P(w_P, X.R_PN * v_N.linear() - w_P.cross(X.P_r_PN));
    const Force h_P = I.expressedIn(X.R_PN, X.P_r_PN) * v_P;
    const Force expected = X.toParent(I * v_N);
    EXPECT_EIGEN_NEAR(h_P.angular(), expected.angular(), 1e-12);
    EXPECT_EIGEN_NEAR(h_P.linear(), expected.linear(), 1e-12);
    EXPECT_EIGEN_NEAR(X.toChild(v_P).linear(), v_N.linear(), 1e-12);
  }
}

TEST(SpatialInertia, WeldingIsAdditive) {
  std::mt19937 rng(7);
  const SpatialInertia a = testing::randomInertia(rng), b = testing::randomInertia(rng);
  const Motion v(testing::randomVector(rng), testing::randomVector(rng));
  const Force sum = (a + b) * v, parts = a * v + b * v;
  EXPECT_EIGEN_NEAR(sum.angular(), parts.angular(), 1e-12);
  EXPECT_EIGEN_NEAR(sum.linear(), parts.linear(), 1e-12);
  EXPECT_NEAR((a + b).mass(), a.mass() + b.mass(), 1e-15);
  EXPECT_FALSE(inertiaProblem((a + b).mass(), (a + b).rotationalInertia()));
}

}  // namespace
}  // namespace kinviz
