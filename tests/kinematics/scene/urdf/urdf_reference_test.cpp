// The URDF reader against two other tools reading the same files (test-only; neither is linked
// into kinviz): forward kinematics against KDL's URDF parser (kdl_parser, TreeFkSolverPos), and
// inverse dynamics and the mass matrix against MuJoCo 2.2's own URDF loader (mj_loadXML), at
// random configurations, rates and accelerations; agreement to 1e-10.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <Eigen/Core>
#include <chrono>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

std::string robotPath(const std::string& name) {
  return std::string(KINVIZ_SOURCE_DIR) + "/assets/robots/" + name + ".urdf";
}

// Random q for every coordinate, a mimic joint's q = k q_j + c as the scene links it.
Eigen::VectorXd randomCoordinates(const Model& m, std::mt19937& rng, double range) {
  std::uniform_real_distribution<double> u(-range, range);
  Eigen::VectorXd q(m.coordinates.size());
  for (auto& x : q) x = u(rng);
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
    const Coordinate& c = m.coordinates[i];
    if (c.kind == MotionKind::Linked && c.link.coordinate >= 0)
      q(Eigen::Index(i)) = c.link.scale * q(c.link.coordinate) + c.link.offset;
  }
  return q;
}

class KdlAgreement : public ::testing::TestWithParam<const char*> {};

TEST_P(KdlAgreement, ForwardKinematicsOfEveryLink) {
  const std::string path = robotPath(GetParam());
  const Scene scene = loadSceneFile(path);
  const Model& m = scene.model;
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(path, tree));
  KDL::TreeFkSolverPos_recursive fk(tree);
  std::mt19937 rng(24);
  double worst = 0.0;
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = randomCoordinates(m, rng, 2.0);
    Data data(m);
    for (std::size_t i = 0; i < m.coordinates.size(); ++i)
      data.q[i] = Jet{q(Eigen::Index(i)), 0, 0};
    forwardKinematics(m, data);
    KDL::JntArray kq(tree.getNrOfJoints());
    for (const auto& [name, element] : tree.getSegments()) {
      const KDL::Joint& j = element.segment.getJoint();
      if (j.getType() == KDL::Joint::None) continue;
      const int c = m.coordinateIndex(j.getName());
      ASSERT_GE(c, 0) << j.getName();
      kq(element.q_nr) = q(c);
    }
    for (std::size_t f = 1; f < m.frames.size(); ++f) {
      KDL::Frame T;
      ASSERT_GE(fk.JntToCart(kq, T, m.frames[f].name), 0) << m.frames[f].name;
      const NodeState s = frameState(m, data, int(f));
      for (int r = 0; r < 3; ++r) {
        worst = std::max(worst, std::abs(s.I_r_ON(r) - T.p(r)));
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(s.R_IN(r, c) - T.M(r, c)));
      }
    }
  }
  std::printf("KDL %s: largest difference of a link's pose %.3g\n", GetParam(), worst);
  EXPECT_LT(worst, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Robots, KdlAgreement,
                         ::testing::Values("ur5", "diff_drive", "gripper", "stage"));

// MuJoCo's URDF loader: fixed links fused into their parents (fusestatic), visuals discarded,
// inertias as written (inertiafromgeom is 'auto': a link with an <inertial> keeps it), angles in
// radians, no armature or damping in these files; contacts and constraints (joint limits)
// disabled, so mj_inverse is the rigid-body inverse dynamics alone.
class MujocoAgreement : public ::testing::TestWithParam<const char*> {};

TEST_P(MujocoAgreement, InverseDynamicsAndMassMatrix) {
  const std::string path = robotPath(GetParam());
  const Scene scene = loadSceneFile(path);
  const Model& m = scene.model;
  char error[1000] = "";
  mjModel* mj = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  ASSERT_NE(mj, nullptr) << error;
  mj->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_CONSTRAINT | mjDSBL_PASSIVE;
  mjData* d = mj_makeData(mj);
  const int n = int(m.coordinates.size());
  ASSERT_EQ(mj->nv, n);
  std::vector<int> dof(static_cast<std::size_t>(n), 0);  // kinviz coordinate -> MuJoCo dof
  for (int i = 0; i < n; ++i) {
    const int j = mj_name2id(mj, mjOBJ_JOINT, m.coordinates[std::size_t(i)].name.c_str());
    ASSERT_GE(j, 0) << m.coordinates[std::size_t(i)].name;
    dof[std::size_t(i)] = mj->jnt_dofadr[j];
    EXPECT_EQ(mj->jnt_qposadr[j], mj->jnt_dofadr[j]);
  }
  for (int k = 0; k < 3; ++k) mj->opt.gravity[k] = m.gravity(k);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double worst_tau = 0.0, worst_M = 0.0;
  DynamicsData dd(m);
  for (int sample = 0; sample < 20; ++sample) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) q(i) = u(rng), qd(i) = u(rng), qdd(i) = u(rng);
    for (int i = 0; i < n; ++i) {
      d->qpos[dof[std::size_t(i)]] = q(i);
      d->qvel[dof[std::size_t(i)]] = qd(i);
      d->qacc[dof[std::size_t(i)]] = qdd(i);
    }
    mj_inverse(mj, d);
    const Eigen::VectorXd tau = rnea(m, dd, q, qd, qdd);
    const Eigen::MatrixXd M = crba(m, dd, q);
    std::vector<mjtNum> full(std::size_t(n * n));
    mj_fullM(mj, full.data(), d->qM);
    for (int i = 0; i < n; ++i) {
      const int a = dof[std::size_t(i)];
      worst_tau = std::max(worst_tau, std::abs(tau(i) - d->qfrc_inverse[a]));
      for (int j = 0; j < n; ++j)
        worst_M =
            std::max(worst_M, std::abs(M(i, j) - full[std::size_t(a * n + dof[std::size_t(j)])]));
    }
  }
  std::printf("MuJoCo %s: largest difference of tau %.3g N m, of M %.3g\n", GetParam(), worst_tau,
              worst_M);
  EXPECT_LT(worst_tau, 1e-10);
  EXPECT_LT(worst_M, 1e-10);
  mj_deleteData(d);
  mj_deleteModel(mj);
}

INSTANTIATE_TEST_SUITE_P(Robots, MujocoAgreement,
                         ::testing::Values("ur5", "diff_drive", "gripper", "stage"));

}  // namespace
}  // namespace kinviz
