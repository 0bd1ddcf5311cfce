// Dynamics speed on the 6-DOF UR5-dimension arm of assets/scenes/spatial_arm.yaml, side by side
// with Orocos KDL 1.5 (ChainIdSolver_RNE, ChainDynParam) and MuJoCo 2.2 (mj_rne, mj_crb) on
// the same chain with the same inertias. Before timing, the program checks that the three
// agree on the joint torques, the mass matrix and the forward-dynamics accelerations at random
// states, and exits 1 when they differ by more than 1e-10. KDL and MuJoCo are linked only here.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolvervel_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "kinematics/dynamics/aba.hpp"
#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace {

using namespace kinviz;

// ---------------------------------------------------------------------------------------------
// The arm in three libraries
// ---------------------------------------------------------------------------------------------

// The arm with the link inertias of its scene file.
const Model& arm() {
  static const Model m = [] {
    Model model =
        loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/spatial_arm.yaml").model;
    if (!model.hasInertia()) {
      std::fprintf(stderr, "spatial_arm.yaml has no inertias\n");
      std::exit(1);
    }
    return model;
  }();
  return m;
}

// The arm's bodies (moving nodes with the fixed placement nodes welded on): a serial chain of
// revolute joints about z, coordinate k on body k.
std::vector<Node> armBodies(const Model& m) {
  const std::vector<Node> bodies = DynamicsData(m).bodies;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const Node& b = bodies[k];
    if (b.joint != AxisJoint::Revolute || b.axis != Eigen::Vector3d::UnitZ() ||
        b.coordinate != int(k) || b.parent != int(k) - 1) {
      std::fprintf(stderr, "the arm is not a serial chain of revolute z joints\n");
      std::exit(1);
    }
  }
  return bodies;
}

KDL::Frame kdlFrame(const Eigen::Matrix3d& R, const Eigen::Vector3d& r) {
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(r.x(), r.y(), r.z()));
}

// KDL segment k: the joint about z at its root, then its tip frame = the next body's placement.
// KDL expresses the segment's inertia in the tip frame, so each body is moved there.
KDL::Chain kdlChain(const Model& m) {
  const std::vector<Node> bodies = armBodies(m);
  KDL::Chain chain;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // placement of the tip in the body
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    if (k + 1 < bodies.size()) {
      R = bodies[k + 1].R_placement;
      r = bodies[k + 1].r_placement;
    }
    const SpatialInertia& I = bodies[k].inertia;
    const Eigen::Vector3d c = R.transpose() * (I.centreOfMass() - r);
    const Eigen::Matrix3d Ic = R.transpose() * I.rotationalInertia() * R;
    const KDL::RigidBodyInertia inertia(
        I.mass(), KDL::Vector(c.x(), c.y(), c.z()),
        KDL::RotationalInertia(Ic(0, 0), Ic(1, 1), Ic(2, 2), Ic(0, 1), Ic(0, 2), Ic(1, 2)));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), kdlFrame(R, r), inertia));
  }
  return chain;
}

// MuJoCo: nested bodies placed like the arm's bodies, a hinge about z at each body's origin and
// the body's inertia (full tensor about the centre of mass, in the body frame).
mjModel* mujocoModel(const Model& m) {
  const std::vector<Node> bodies = armBodies(m);
  std::ostringstream xml;
  xml.precision(17);
  const Eigen::Vector3d& g = m.gravity;
  xml << "<mujoco><compiler angle='radian' inertiafromgeom='false'/>"
      << "<option gravity='" << g.x() << ' ' << g.y() << ' ' << g.z() << "'/><worldbody>";
  for (const Node& b : bodies) {
    const Eigen::Quaterniond quat(b.R_placement);
    const SpatialInertia& I = b.inertia;
    const Eigen::Matrix3d& Ic = I.rotationalInertia();
    xml << "<body name='" << b.name << "' pos='" << b.r_placement.transpose() << "' quat='"
        << quat.w() << ' ' << quat.x() << ' ' << quat.y() << ' ' << quat.z() << "'>"
        << "<joint type='hinge' axis='0 0 1'/><inertial pos='" << I.centreOfMass().transpose()
        << "' mass='" << I.mass() << "' fullinertia='" << Ic(0, 0) << ' ' << Ic(1, 1) << ' '
        << Ic(2, 2) << ' ' << Ic(0, 1) << ' ' << Ic(0, 2) << ' ' << Ic(1, 2) << "'/>";
  }
  for (std::size_t k = 0; k < bodies.size(); ++k) xml << "</body>";
  xml << "</worldbody></mujoco>";
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("kinviz_dynamics_bench_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << xml.str();
  char error[1000] = "";
  mjModel* model = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
  std::filesystem::remove(file);
  if (!model) {
    std::fprintf(stderr, "MuJoCo: %s\n", error);
    std::exit(1);
  }
  return model;
}

struct Libraries {
  const Model& model = arm();
  KDL::Chain chain = kdlChain(model);
  mjModel* mj = mujocoModel(model);
  mjData* mjd = mj_makeData(mj);
  const int n = int(model.coordinates.size());
};

Libraries& libs() {
  static Libraries l;
  return l;
}

struct State {
  Eigen::VectorXd q, qd, qdd, tau;
};

std::vector<State> states(int count) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const int n = libs().n;
  std::vector<State> out(count);
  for (State& s : out) {
    s.q = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
    s.qd = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
    s.qdd = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
    s.tau = Eigen::VectorXd::NullaryExpr(n, [&] { return 10.0 * u(rng); });
  }
  return out;
}

KDL::JntArray jnt(const Eigen::VectorXd& x) {
  KDL::JntArray a(unsigned(x.size()));
  a.data = x;
  return a;
}

void mujocoSetState(const State& s) {
  Libraries& l = libs();
  for (int k = 0; k < l.n; ++k) {
    l.mjd->qpos[k] = s.q(k);
    l.mjd->qvel[k] = s.qd(k);
    l.mjd->qacc[k] = s.qdd(k);
    l.mjd->qfrc_applied[k] = s.tau(k);
  }
}

// mj_rne needs the positions and velocities of the kinematics stage.
void mujocoRne(Eigen::VectorXd& tau) {
  Libraries& l = libs();
  mj_kinematics(l.mj, l.mjd);
  mj_comPos(l.mj, l.mjd);
  mj_comVel(l.mj, l.mjd);
  mj_rne(l.mj, l.mjd, 1, tau.data());
}

void mujocoMassMatrix(Eigen::MatrixXd& M) {
  Libraries& l = libs();
  mj_kinematics(l.mj, l.mjd);
  mj_comPos(l.mj, l.mjd);
  mj_crb(l.mj, l.mjd);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> full(l.n, l.n);
  mj_fullM(l.mj, full.data(), l.mjd->qM);
  M = full;
}

// ---------------------------------------------------------------------------------------------
// Agreement, checked before any timing
// ---------------------------------------------------------------------------------------------

bool checkAgreement() {
  Libraries& l = libs();
  DynamicsData data(l.model);
  KDL::ChainIdSolver_RNE kdl_rne(
      l.chain, KDL::Vector(l.model.gravity.x(), l.model.gravity.y(), l.model.gravity.z()));
  KDL::ChainDynParam kdl_dyn(
      l.chain, KDL::Vector(l.model.gravity.x(), l.model.gravity.y(), l.model.gravity.z()));
  double tau_kdl = 0, tau_mj = 0, M_kdl = 0, M_mj = 0, qdd_mj = 0, scale = 0, qdd_scale = 0;
  for (const State& s : states(200)) {
    const Eigen::VectorXd tau = rnea(l.model, data, s.q, s.qd, s.qdd);
    const Eigen::MatrixXd M = crba(l.model, data, s.q);
    const Eigen::VectorXd qdd = aba(l.model, data, s.q, s.qd, s.tau);
    scale = std::max(scale, tau.lpNorm<Eigen::Infinity>());
    qdd_scale = std::max(qdd_scale, qdd.lpNorm<Eigen::Infinity>());

    KDL::JntArray out(unsigned(l.n));
    KDL::Wrenches none(l.chain.getNrOfSegments(), KDL::Wrench::Zero());
    kdl_rne.CartToJnt(jnt(s.q), jnt(s.qd), jnt(s.qdd), none, out);
    tau_kdl = std::max(tau_kdl, (out.data - tau).lpNorm<Eigen::Infinity>());
    KDL::JntSpaceInertiaMatrix H(unsigned(l.n));
    kdl_dyn.JntToMass(jnt(s.q), H);
    M_kdl = std::max(M_kdl, (H.data - M).lpNorm<Eigen::Infinity>());

    mujocoSetState(s);
    Eigen::VectorXd tm(l.n);
    mujocoRne(tm);
    tau_mj = std::max(tau_mj, (tm - tau).lpNorm<Eigen::Infinity>());
    Eigen::MatrixXd Mm;
    mujocoMassMatrix(Mm);
    M_mj = std::max(M_mj, (Mm - M).lpNorm<Eigen::Infinity>());
    mj_forward(l.mj, l.mjd);
    qdd_mj = std::max(
        qdd_mj, (Eigen::Map<Eigen::VectorXd>(l.mjd->qacc, l.n) - qdd).lpNorm<Eigen::Infinity>());
  }
  std::printf(
      "agreement over 200 random states, max |difference| (torques up to %.1f N m, accelerations "
      "up to %.0f rad/s^2):\n"
      "  tau: KDL %.2e, MuJoCo %.2e;  M: KDL %.2e, MuJoCo %.2e;  qdd (ABA): MuJoCo %.2e "
      "(relative %.2e)\n",
      scale, qdd_scale, tau_kdl, tau_mj, M_kdl, M_mj, qdd_mj, qdd_mj / qdd_scale);
  // Torques and M to 1e-10 absolute; accelerations to 1e-10 relative (M^-1 amplifies rounding
  // by the condition number of M, about 1e4 for this arm's light wrist).
  const double tol = 1e-10;
  const bool ok =
      tau_kdl <= tol && tau_mj <= tol && M_kdl <= tol && M_mj <= tol && qdd_mj <= tol * qdd_scale;
  if (!ok) std::printf("DISAGREEMENT above %.0e\n", tol);
  return ok;
}

// ---------------------------------------------------------------------------------------------
// Timings
// ---------------------------------------------------------------------------------------------

constexpr int kStates = 64;

void BM_Rnea_kinviz(benchmark::State& st) {
  const auto s = states(kStates);
  DynamicsData data(libs().model);
  int k = 0;
  for (auto _ : st) {
    const State& x = s[k++ % kStates];
    benchmark::DoNotOptimize(rnea(libs().model, data, x.q, x.qd, x.qdd).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Rnea_kinviz);

void BM_Rnea_KDL(benchmark::State& st) {
  const auto s = states(kStates);
  Libraries& l = libs();
  KDL::ChainIdSolver_RNE solver(
      l.chain, KDL::Vector(l.model.gravity.x(), l.model.gravity.y(), l.model.gravity.z()));
  std::vector<KDL::JntArray> q, qd, qdd;
  for (const State& x : s) {
    q.push_back(jnt(x.q));
    qd.push_back(jnt(x.qd));
    qdd.push_back(jnt(x.qdd));
  }
  KDL::Wrenches none(l.chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray out(unsigned(l.n));
  int k = 0;
  for (auto _ : st) {
    const int i = k++ % kStates;
    solver.CartToJnt(q[i], qd[i], qdd[i], none, out);
    benchmark::DoNotOptimize(out.data.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Rnea_KDL);

// MuJoCo's mj_rne starts from its kinematics stage, so that stage is timed with it.
void BM_Rnea_MuJoCo(benchmark::State& st) {
  const auto s = states(kStates);
  Eigen::VectorXd tau(libs().n);
  int k = 0;
  for (auto _ : st) {
    mujocoSetState(s[k++ % kStates]);
    mujocoRne(tau);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Rnea_MuJoCo);

void BM_MassMatrix_kinviz(benchmark::State& st) {
  const auto s = states(kStates);
  DynamicsData data(libs().model);
  int k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(crba(libs().model, data, s[k++ % kStates].q).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MassMatrix_kinviz);

void BM_MassMatrix_KDL(benchmark::State& st) {
  const auto s = states(kStates);
  Libraries& l = libs();
  KDL::ChainDynParam solver(
      l.chain, KDL::Vector(l.model.gravity.x(), l.model.gravity.y(), l.model.gravity.z()));
  std::vector<KDL::JntArray> q;
  for (const State& x : s) q.push_back(jnt(x.q));
  KDL::JntSpaceInertiaMatrix H(unsigned(l.n));
  int k = 0;
  for (auto _ : st) {
    solver.JntToMass(q[k++ % kStates], H);
    benchmark::DoNotOptimize(H.data.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MassMatrix_KDL);

// mj_kinematics + mj_comPos + mj_crb (MuJoCo's own sparse qM, not expanded).
void BM_MassMatrix_MuJoCo(benchmark::State& st) {
  const auto s = states(kStates);
  Libraries& l = libs();
  int k = 0;
  for (auto _ : st) {
    mujocoSetState(s[k++ % kStates]);
    mj_kinematics(l.mj, l.mjd);
    mj_comPos(l.mj, l.mjd);
    mj_crb(l.mj, l.mjd);
    benchmark::DoNotOptimize(l.mjd->qM);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MassMatrix_MuJoCo);

void BM_Aba_kinviz(benchmark::State& st) {
  const auto s = states(kStates);
  DynamicsData data(libs().model);
  int k = 0;
  for (auto _ : st) {
    const State& x = s[k++ % kStates];
    benchmark::DoNotOptimize(aba(libs().model, data, x.q, x.qd, x.tau).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Aba_kinviz);

// Forward dynamics the way MuJoCo does it for a chain: the whole mj_forward pipeline.
void BM_ForwardDynamics_MuJoCo(benchmark::State& st) {
  const auto s = states(kStates);
  Libraries& l = libs();
  int k = 0;
  for (auto _ : st) {
    mujocoSetState(s[k++ % kStates]);
    mj_forward(l.mj, l.mjd);
    benchmark::DoNotOptimize(l.mjd->qacc);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ForwardDynamics_MuJoCo);

// Poses, twists and accelerations of every node from (q, qd, qdd) against KDL's pose+velocity
// solver (which computes less: no accelerations).
void BM_ForwardKinematicsAcc_kinviz(benchmark::State& st) {
  const auto s = states(kStates);
  const Model& m = libs().model;
  Data data(m);
  int k = 0;
  for (auto _ : st) {
    const State& x = s[k++ % kStates];
    for (int i = 0; i < libs().n; ++i) data.q[i] = {x.q(i), x.qd(i), x.qdd(i)};
    forwardKinematics(m, data);
    benchmark::DoNotOptimize(data.nodes.back().I_a_N);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ForwardKinematicsAcc_kinviz);

void BM_ForwardKinematicsVel_KDL(benchmark::State& st) {
  const auto s = states(kStates);
  KDL::ChainFkSolverVel_recursive solver(libs().chain);
  std::vector<KDL::JntArrayVel> in;
  for (const State& x : s) in.emplace_back(jnt(x.q), jnt(x.qd));
  KDL::FrameVel out;
  int k = 0;
  for (auto _ : st) {
    solver.JntToCart(in[k++ % kStates], out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ForwardKinematicsVel_KDL);

}  // namespace

int main(int argc, char** argv) {
  mju_user_warning = nullptr;
  if (!checkAgreement()) return 1;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  mj_deleteData(libs().mjd);
  mj_deleteModel(libs().mj);
  return 0;
}
