// The built-in example scenes of assets/scenes, each checked against the closed forms of the
// subject documents (or an independent computation written here).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "kinematics/algorithm/icr.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/motion/jet.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/spatial/euler.hpp"
#include "kinematics/spatial/rotation.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-9;

std::string scenePath(const std::string& name) {
  return std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml";
}

Scene load(const std::string& name) {
  return loadSceneFile(scenePath(name));
}

int frameOf(const Scene& s, const std::string& name) {
  const int i = s.model.frameIndex(name);
  EXPECT_GE(i, 0) << "no frame " << name;
  return i;
}

int pointOf(const Scene& s, const std::string& name) {
  const int i = s.model.pointIndex(name);
  EXPECT_GE(i, 0) << "no point " << name;
  return i;
}

const Jet& coordinate(const Scene& s, const Data& d, const std::string& name) {
  const int i = s.model.coordinateIndex(name);
  EXPECT_GE(i, 0) << "no coordinate " << name;
  return d.q[std::size_t(std::max(i, 0))];
}

double param(const Scene& s, const std::string& name) {
  const auto it = s.parameters.find(name);
  EXPECT_NE(it, s.parameters.end()) << "no parameter " << name;
  return it == s.parameters.end() ? 0.0 : it->second;
}

std::vector<double> sampleTimes(const Model& m, int n) {
  std::vector<double> out;
  for (int k = 0; k < n; ++k)
    out.push_back(m.start_time + (m.end_time - m.start_time) * (k + 0.37) / n);
  return out;
}

bool allFinite(const Data& d) {
  for (const Jet& q : d.q)
    if (!std::isfinite(q.v) || !std::isfinite(q.d) || !std::isfinite(q.dd)) return false;
  for (const NodeState& n : d.nodes) {
    if (!n.R_IN.allFinite() || !n.I_r_ON.allFinite() || !n.I_omega_IN.allFinite() ||
        !n.I_alpha_IN.allFinite() || !n.I_v_N.allFinite() || !n.I_a_N.allFinite())
      return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------

TEST(Examples, EveryExampleLoadsAndEvaluatesWithoutNaN) {
  const std::filesystem::path dir = std::filesystem::path(KINVIZ_SOURCE_DIR) / "assets/scenes";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    Scene scene;
    ASSERT_NO_THROW(scene = loadSceneFile(entry.path().string()));
    EXPECT_FALSE(scene.model.frames.empty());
    Data data(scene.model);
    for (double t : sampleTimes(scene.model, 9)) {
      ASSERT_NO_THROW(evaluate(scene.model, data, t)) << "t = " << t;
      EXPECT_TRUE(allFinite(data)) << "t = " << t;
      for (std::size_t p = 0; p < scene.model.points.size(); ++p) {
        const PointState ps = pointState(scene.model, data, int(p));
        EXPECT_TRUE(ps.I_r_OP.allFinite() && ps.I_v_P.allFinite() && ps.I_a_P.allFinite());
      }
    }
    ++count;
  }
  EXPECT_GE(count, 14);
}

TEST(Examples, RotatingFrameVelocityByBothApproaches) {
  const Scene s = load("rotating_frame");
  const double l = param(s, "l"), w = param(s, "w");
  const int B = frameOf(s, "B"), P = pointOf(s, "P");
  Data d(s.model);
  for (double t : sampleTimes(s.model, 7)) {
    evaluate(s.model, d, t);
    const NodeState b = frameState(s.model, d, B);
    const Eigen::Matrix3d R_BI = b.R_IN.transpose();
    const double phi = w * t, phi_dot = w;
    EXPECT_EIGEN_NEAR(b.R_IN, rotZ(phi), kTol);
    const Eigen::Vector3d expected(l * phi_dot, 0.0, 0.0);
    // Approach 1: rotate the inertial derivative into B.
    const Eigen::Vector3d B_v_P_rotated = R_BI * pointState(s.model, d, P).I_v_P;
    // Approach 2: derivative in the moving frame, d(B_r)/dt = 0 plus B_omega x B_r.
    const Eigen::Vector3d B_r_OP(0.0, -l, 0.0);
    const Eigen::Vector3d B_omega_IB = R_BI * b.I_omega_IN;
    const Eigen::Vector3d B_v_P_moving = Eigen::Vector3d::Zero() + B_omega_IB.cross(B_r_OP);
    EXPECT_EIGEN_NEAR(B_v_P_rotated, expected, kTol) << "t = " << t;
    EXPECT_EIGEN_NEAR(B_v_P_moving, expected, kTol) << "t = " << t;
  }
}

TEST(Examples, OneLinkTipVelocityAndAcceleration) {
  const Scene s = load("one_link");
  const double a1 = param(s, "a1"), w = param(s, "w");
  const int P = pointOf(s, "P");
  Data d(s.model);
  for (double t : sampleTimes(s.model, 7)) {
    evaluate(s.model, d, t);
    const double th = kPi / 8 + w * t, thd = w, thdd = 0.0;
    const double c1 = std::cos(th), s1 = std::sin(th);
    const PointState p = pointState(s.model, d, P);
    EXPECT_EIGEN_NEAR(p.I_r_OP, Eigen::Vector3d(a1 * c1, a1 * s1, 0), kTol);
    EXPECT_EIGEN_NEAR(p.I_v_P, Eigen::Vector3d(-a1 * s1 * thd, a1 * c1 * thd, 0), kTol);
    // d/dt (-a1 s1 thd, a1 c1 thd) = (-a1 c1 thd^2 - a1 s1 thdd, -a1 s1 thd^2 + a1 c1 thdd)
    EXPECT_EIGEN_NEAR(p.I_a_P,
                      Eigen::Vector3d(-a1 * c1 * thd * thd - a1 * s1 * thdd,
                                      -a1 * s1 * thd * thd + a1 * c1 * thdd, 0),
                      kTol);
  }
}

TEST(Examples, TwoLinkTipPositionVelocityAcceleration) {
  const Scene s = load("two_link");
  const double a1 = param(s, "a1"), a2 = param(s, "a2");
  const int F2 = frameOf(s, "F2"), P = pointOf(s, "P"), Q = pointOf(s, "Q");
  Data d(s.model);
  for (double t : sampleTimes(s.model, 9)) {
    evaluate(s.model, d, t);
    const double t1 = kPi / 6 + 0.45 * std::sin(0.9 * t), t1d = 0.45 * 0.9 * std::cos(0.9 * t),
                 t1dd = -0.45 * 0.81 * std::sin(0.9 * t);
    const double t2 = kPi / 3 + 0.6 * std::sin(1.4 * t), t2d = 0.6 * 1.4 * std::cos(1.4 * t),
                 t2dd = -0.6 * 1.96 * std::sin(1.4 * t);
    const double c1 = std::cos(t1), s1 = std::sin(t1), c12 = std::cos(t1 + t2),
                 s12 = std::sin(t1 + t2), t12d = t1d + t2d, t12dd = t1dd + t2dd;
    const PointState q = pointState(s.model, d, Q), p = pointState(s.model, d, P);
    EXPECT_EIGEN_NEAR(q.I_r_OP, Eigen::Vector3d(a1 * c1 + a2 * c12, a1 * s1 + a2 * s12, 0), kTol);
    // The seed's direct differentiation of the tip position.
    const Eigen::Vector3d v_direct(-a1 * s1 * t1d - a2 * s12 * t12d,
                                   a1 * c1 * t1d + a2 * c12 * t12d, 0);
    EXPECT_EIGEN_NEAR(q.I_v_P, v_direct, kTol) << "t = " << t;
    // v_Q = v_P + omega_F2 x r_PQ.
    const Eigen::Vector3d omega = frameState(s.model, d, F2).I_omega_IN;
    EXPECT_EIGEN_NEAR(Eigen::Vector3d(0, 0, t12d), omega, kTol);
    EXPECT_EIGEN_NEAR(Eigen::Vector3d(p.I_v_P + omega.cross(q.I_r_OP - p.I_r_OP)), v_direct, kTol);
    const Eigen::Vector3d a_direct(
        -a1 * c1 * t1d * t1d - a1 * s1 * t1dd - a2 * c12 * t12d * t12d - a2 * s12 * t12dd,
        -a1 * s1 * t1d * t1d + a1 * c1 * t1dd - a2 * s12 * t12d * t12d + a2 * c12 * t12dd, 0);
    EXPECT_EIGEN_NEAR(q.I_a_P, a_direct, kTol) << "t = " << t;
  }
}

TEST(Examples, FrameTransformHeadToTailAndHomogeneous) {
  const Scene s = load("frame_transform");
  const double bx = param(s, "bx"), by = param(s, "by");
  const int B = frameOf(s, "B"), P = pointOf(s, "P"), PB = pointOf(s, "B");
  const Eigen::Vector3d B_r_BP = s.model.points[std::size_t(P)].position;
  Data d(s.model);
  for (double t : sampleTimes(s.model, 7)) {
    evaluate(s.model, d, t);
    const NodeState b = frameState(s.model, d, B);
    const Eigen::Vector3d I_r_OB(bx + 0.3 * std::sin(0.8 * t), by + 0.2 * std::sin(1.1 * t), 0);
    const Eigen::Matrix3d R_IB = rotZ(0.5 + 0.3 * std::sin(0.7 * t));
    EXPECT_EIGEN_NEAR(b.I_r_ON, I_r_OB, kTol);
    EXPECT_EIGEN_NEAR(b.R_IN, R_IB, kTol);
    EXPECT_EIGEN_NEAR(pointState(s.model, d, PB).I_r_OP, I_r_OB, kTol);
    const Eigen::Vector3d I_r_OP = pointState(s.model, d, P).I_r_OP;
    EXPECT_EIGEN_NEAR(I_r_OP, Eigen::Vector3d(I_r_OB + R_IB * B_r_BP), kTol);
    Eigen::Matrix4d T_IB = Eigen::Matrix4d::Identity();
    T_IB.topLeftCorner<3, 3>() = R_IB;
    T_IB.topRightCorner<3, 1>() = I_r_OB;
    const Eigen::Vector4d h = T_IB * B_r_BP.homogeneous();
    EXPECT_EIGEN_NEAR(I_r_OP, Eigen::Vector3d(h.head<3>()), kTol);
    EXPECT_DOUBLE_EQ(h(3), 1.0);
  }
}

void checkEulerScene(const std::string& name, const EulerSequence& seq) {
  const Scene s = load(name);
  const int B = frameOf(s, "B");
  Data d(s.model);
  for (double t : {0.3, 0.5, 1.05, 1.5, 1.9, 2.15, 2.5, 3.0, 3.4}) {
    evaluate(s.model, d, t);
    const Jet& q1 = coordinate(s, d, "psi");
    const Jet& q2 = coordinate(s, d, "theta");
    const Jet& q3 = coordinate(s, d, "phi");
    const Eigen::Vector3d q(q1.v, q2.v, q3.v), qd(q1.d, q2.d, q3.d), qdd(q1.dd, q2.dd, q3.dd);
    const NodeState b = frameState(s.model, d, B);
    EXPECT_EIGEN_NEAR(b.R_IN, eulerToRotation(seq, q), kTol) << name << " t = " << t;
    const Eigen::Matrix3d E = eulerRateMatrix(seq, q, ExpressedIn::Inertial);
    const Eigen::Matrix3d Edot = eulerRateMatrixDerivative(seq, q, qd, ExpressedIn::Inertial);
    EXPECT_EIGEN_NEAR(b.I_omega_IN, Eigen::Vector3d(E * qd), kTol) << name << " t = " << t;
    EXPECT_EIGEN_NEAR(b.I_alpha_IN, Eigen::Vector3d(E * qdd + Edot * qd), kTol)
        << name << " t = " << t;
    // The body-frame components agree too.
    const Eigen::Matrix3d EB = eulerRateMatrix(seq, q, ExpressedIn::Body);
    EXPECT_EIGEN_NEAR(Eigen::Vector3d(b.R_IN.transpose() * b.I_omega_IN), Eigen::Vector3d(EB * qd),
                      kTol);
  }
  // The keyframed angles actually move somewhere in the time span.
  evaluate(s.model, d, 3.4);
  EXPECT_GT(std::abs(coordinate(s, d, "phi").v), 0.1);
}

TEST(Examples, EulerZxzMatchesEulerModule) {
  checkEulerScene("euler_zxz", kEulerZxz);
}

TEST(Examples, TaitBryanZyxMatchesEulerModule) {
  checkEulerScene("tait_bryan_zyx", kTaitBryanZyx);
}

TEST(Examples, RollingWheelContactIsIcrAndRimTracesCycloid) {
  const Scene s = load("rolling_wheel");
  const double r = param(s, "r"), w = param(s, "w");
  const int W = frameOf(s, "W"), R = pointOf(s, "R");
  Data d(s.model);
  for (double t : sampleTimes(s.model, 9)) {
    evaluate(s.model, d, t);
    const NodeState wheel = frameState(s.model, d, W);
    const double omega = wheel.I_omega_IN.z();
    EXPECT_NEAR(omega, -w, kTol);
    // Centre: v = r * (rolling speed) along x.
    EXPECT_EIGEN_NEAR(wheel.I_v_N, Eigen::Vector3d(-r * omega, 0, 0), kTol);
    const double x_centre = r * w * t;
    EXPECT_EIGEN_NEAR(wheel.I_r_ON, Eigen::Vector3d(x_centre, r, 0), kTol);
    // The wheel's material point now touching the ground has zero velocity.
    const Eigen::Vector3d W_r_contact = wheel.R_IN.transpose() * Eigen::Vector3d(0, -r, 0);
    const PointState contact = pointState(s.model, d, W, W_r_contact);
    EXPECT_EIGEN_NEAR(contact.I_r_OP, Eigen::Vector3d(x_centre, 0, 0), kTol);
    EXPECT_EIGEN_NEAR(contact.I_v_P, Eigen::Vector3d::Zero(), kTol);
    const Icr icr = planarIcr(wheel);
    ASSERT_FALSE(icr.at_infinity);
    EXPECT_EIGEN_NEAR(icr.I_r_OC, Eigen::Vector3d(x_centre, 0, 0), kTol);
    // Rim point R (at the bottom at t = 0): the cycloid.
    const double roll = w * t;
    EXPECT_EIGEN_NEAR(pointState(s.model, d, R).I_r_OP,
                      Eigen::Vector3d(r * (roll - std::sin(roll)), r * (1 - std::cos(roll)), 0),
                      kTol);
  }
}

// Independent RK4 of the unicycle x' = v cos(theta), y' = v sin(theta) with theta known in
// closed form, steps of h from 0 to t (t / h an integer).
template <typename V, typename Th>
Eigen::Vector2d unicycleRk4(V v, Th theta, double t, int steps) {
  const double h = t / steps;
  Eigen::Vector2d p(0, 0);
  const auto f = [&](double tau) {
    return Eigen::Vector2d(v(tau) * std::cos(theta(tau)), v(tau) * std::sin(theta(tau)));
  };
  for (int k = 0; k < steps; ++k) {
    const double tk = k * h;
    // The right-hand side depends on time only (theta is known), so RK4 is Simpson's rule.
    p += (h / 6.0) * (f(tk) + 4.0 * f(tk + 0.5 * h) + f(tk + h));
  }
  return p;
}

TEST(Examples, DiffDriveVelocitiesIcrAndIntegratedPose) {
  const Scene s = load("diff_drive");
  const double r = param(s, "r"), b = param(s, "b");
  const int robot = frameOf(s, "robot"), left = frameOf(s, "left");
  const auto wl = [](double t) { return 6 + 2 * std::sin(0.6 * t); };
  const auto wr = [](double) { return 9.0; };
  const auto v = [&](double t) { return r * (wr(t) + wl(t)) / 2; };
  // theta = integral of r (w_r - w_l) / b, in closed form.
  const auto theta = [&](double t) {
    return r / b * (3 * t - (2 / 0.6) * (1 - std::cos(0.6 * t)));
  };
  Data d(s.model);
  for (double t : {0.5, 1.0, 2.5, 4.0, 7.5}) {
    evaluate(s.model, d, t);
    const NodeState n = frameState(s.model, d, robot);
    const double vt = v(t), omega = r * (wr(t) - wl(t)) / b, th = theta(t);
    EXPECT_NEAR(n.I_omega_IN.z(), omega, kTol);
    EXPECT_EIGEN_NEAR(n.I_v_N, Eigen::Vector3d(vt * std::cos(th), vt * std::sin(th), 0), 1e-7);
    // Velocity along the heading, exactly from the inputs given the integrated heading.
    const double heading = coordinate(s, d, "robot.theta").v;
    EXPECT_EIGEN_NEAR(n.I_v_N, Eigen::Vector3d(vt * std::cos(heading), vt * std::sin(heading), 0),
                      kTol);
    EXPECT_NEAR(heading, th, 1e-7);
    EXPECT_NEAR(coordinate(s, d, "robot.theta").d, omega, kTol);
    // Left wheel: its angle is the integral of w_l; its angular velocity adds w_l about its axle.
    const Jet& wheel = coordinate(s, d, "left.angle");
    EXPECT_NEAR(wheel.v, 6 * t + (2 / 0.6) * (1 - std::cos(0.6 * t)), 1e-7);
    EXPECT_NEAR(wheel.d, wl(t), kTol);
    const NodeState lw = frameState(s.model, d, left);
    EXPECT_EIGEN_NEAR(lw.I_omega_IN,
                      Eigen::Vector3d(Eigen::Vector3d(0, 0, omega) + wl(t) * n.R_IN.col(1)), kTol);
    // ICR on the axle line (the robot's y axis) at distance v / omega.
    const Icr icr = planarIcr(n);
    ASSERT_FALSE(icr.at_infinity);
    EXPECT_EIGEN_NEAR(icr.I_r_OC, Eigen::Vector3d(n.I_r_ON + (vt / omega) * n.R_IN.col(1)), kTol);
    // The pose against an independent integration with a 10x smaller step.
    const int steps = int(std::lround(t / (s.model.integration_step / 10)));
    const Eigen::Vector2d p = unicycleRk4(v, theta, t, steps);
    EXPECT_EIGEN_NEAR(Eigen::Vector2d(n.I_r_ON.head<2>()), p, 1e-7) << "t = " << t;
  }
}

TEST(Examples, BicycleYawRateAndIcrFromAxleLines) {
  const Scene s = load("bicycle");
  const double L = param(s, "L");
  const int car = frameOf(s, "car"), fork = frameOf(s, "fork");
  Data d(s.model);
  for (double t : sampleTimes(s.model, 9)) {
    evaluate(s.model, d, t);
    const double v = 1.2, delta = 0.45 * std::sin(0.7 * t);
    EXPECT_NEAR(coordinate(s, d, "delta").v, delta, kTol);
    const NodeState c = frameState(s.model, d, car), f = frameState(s.model, d, fork);
    EXPECT_NEAR(c.I_omega_IN.z(), v * std::tan(delta) / L, kTol);
    EXPECT_NEAR(c.I_v_N.norm(), v, kTol);
    EXPECT_EIGEN_NEAR(f.I_r_ON, Eigen::Vector3d(c.I_r_ON + L * c.R_IN.col(0)), kTol);
    // Intersection of the rear axle line R + s y_car and the front axle line F + u y_fork.
    Eigen::Matrix2d A;
    A.col(0) = c.R_IN.col(1).head<2>();
    A.col(1) = -f.R_IN.col(1).head<2>();
    const Eigen::Vector2d su =
        A.fullPivLu().solve(Eigen::Vector2d((f.I_r_ON - c.I_r_ON).head<2>()));
    const Eigen::Vector2d crossing = c.I_r_ON.head<2>() + su(0) * c.R_IN.col(1).head<2>();
    const Icr icr = planarIcr(c);
    ASSERT_FALSE(icr.at_infinity);
    const double scale = std::max(1.0, crossing.norm());
    EXPECT_EIGEN_NEAR(Eigen::Vector2d(icr.I_r_OC.head<2>()), crossing, kTol * scale) << "t = " << t;
  }
}

// Instant centre P_ij of body j relative to body i; returns false when it is at infinity.
Icr instantCentre(const Scene& s, const Data& d, int i, int j) {
  return relativeIcr(frameState(s.model, d, i), frameState(s.model, d, j));
}

double cross2(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

TEST(Examples, FourBarLoopVelocitiesAndKennedy) {
  const Scene s = load("four_bar");
  const double a = param(s, "a"), b = param(s, "b"), c = param(s, "c"), dd = param(s, "d");
  const int crank = frameOf(s, "crank"), coupler = frameOf(s, "coupler"),
            rocker = frameOf(s, "rocker");
  const int B = pointOf(s, "B"), C = pointOf(s, "C"), D = pointOf(s, "D");
  Data d(s.model);
  int kennedy_checks = 0;
  for (double t : sampleTimes(s.model, 40)) {
    evaluate(s.model, d, t);
    const PointState pb = pointState(s.model, d, B), pc = pointState(s.model, d, C),
                     pd = pointState(s.model, d, D);
    const PointState coupler_end = pointState(s.model, d, coupler, Eigen::Vector3d(b, 0, 0));
    EXPECT_LT((coupler_end.I_r_OP - pc.I_r_OP).norm(), 1e-10) << "t = " << t;
    EXPECT_NEAR((pc.I_r_OP - pb.I_r_OP).norm(), b, 1e-10);
    EXPECT_NEAR((pc.I_r_OP - pd.I_r_OP).norm(), c, 1e-10);
    EXPECT_NEAR((pb.I_r_OP - Eigen::Vector3d::Zero()).norm(), a, 1e-12);
    EXPECT_NEAR(pd.I_r_OP.x(), dd, 1e-12);
    // v_C from the rocker equals v_B + omega3 x r_BC; the same for accelerations.
    const NodeState w3 = frameState(s.model, d, coupler), w4 = frameState(s.model, d, rocker);
    const Eigen::Vector3d r_BC = pc.I_r_OP - pb.I_r_OP;
    EXPECT_EIGEN_NEAR(Eigen::Vector3d(w4.I_omega_IN.cross(pc.I_r_OP - pd.I_r_OP)),
                      Eigen::Vector3d(pb.I_v_P + w3.I_omega_IN.cross(r_BC)), kTol);
    EXPECT_EIGEN_NEAR(pc.I_a_P,
                      Eigen::Vector3d(pb.I_a_P + w3.I_alpha_IN.cross(r_BC) +
                                      w3.I_omega_IN.cross(w3.I_omega_IN.cross(r_BC))),
                      kTol);
    // Rates of the solved angles against central differences of the solved positions.
    const double h = 1e-5;
    const Jet th3 = coordinate(s, d, "theta3"), th4 = coordinate(s, d, "theta4");
    Data dm(s.model), dp(s.model);
    evaluate(s.model, dm, t - h);
    evaluate(s.model, dp, t + h);
    for (const char* name : {"theta3", "theta4"}) {
      const Jet q = coordinate(s, d, name);
      const Jet qm = coordinate(s, dm, name), qp = coordinate(s, dp, name);
      EXPECT_NEAR(q.d, (qp.v - qm.v) / (2 * h), 1e-6) << name << " t = " << t;
      EXPECT_NEAR(q.dd, (qp.d - qm.d) / (2 * h), 1e-6) << name << " t = " << t;
    }
    EXPECT_NE(th3.d, 0.0);
    EXPECT_NE(th4.d, 0.0);
    // Kennedy: the three instant centres of every triple of bodies lie on one line.
    const std::vector<int> bodies = {0, crank, coupler, rocker};
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) {
        for (int k = j + 1; k < 4; ++k) {
          const Icr pij = instantCentre(s, d, bodies[i], bodies[j]);
          const Icr pik = instantCentre(s, d, bodies[i], bodies[k]);
          const Icr pjk = instantCentre(s, d, bodies[j], bodies[k]);
          std::vector<Icr> finite, infinite;
          for (const Icr& p : {pij, pik, pjk}) (p.at_infinity ? infinite : finite).push_back(p);
          if (infinite.size() > 1) continue;  // two parallel directions: nothing to check
          Eigen::Vector3d u, v;
          if (infinite.empty()) {
            u = finite[1].I_r_OC - finite[0].I_r_OC;
            v = finite[2].I_r_OC - finite[0].I_r_OC;
          } else {
            u = finite[1].I_r_OC - finite[0].I_r_OC;
            v = infinite[0].direction;
          }
          EXPECT_LE(std::abs(cross2(u, v)), 1e-9 * std::max(1.0, u.norm() * v.norm()))
              << "bodies " << i << j << k << " t = " << t;
          ++kennedy_checks;
        }
      }
    }
  }
  EXPECT_GE(kennedy_checks, 40 * 3);
}

TEST(Examples, SliderCrankClosedForm) {
  const Scene s = load("slider_crank");
  const double r = param(s, "r"), l = param(s, "l"), w = param(s, "w");
  const int B = pointOf(s, "B");
  Data d(s.model);
  for (double t : sampleTimes(s.model, 15)) {
    evaluate(s.model, d, t);
    const double th = w * t, thd = w, thdd = 0.0;
    const double sn = std::sin(th), cs = std::cos(th);
    const double S = std::sqrt(l * l - r * r * sn * sn);
    const double g = r * r * sn * cs;  // (r^2 / 2) sin(2 theta)
    const double x = r * cs + S;
    const double xd = -r * sn * thd - g * thd / S;
    const double xdd = -r * cs * thd * thd - r * sn * thdd -
                       (r * r * std::cos(2 * th) * thd * thd + g * thdd) / S -
                       g * g * thd * thd / (S * S * S);
    const Jet& sl = coordinate(s, d, "s");
    EXPECT_NEAR(sl.v, x, kTol) << "t = " << t;
    EXPECT_NEAR(sl.d, xd, kTol) << "t = " << t;
    EXPECT_NEAR(sl.dd, xdd, kTol) << "t = " << t;
    const PointState pb = pointState(s.model, d, B);
    EXPECT_EIGEN_NEAR(pb.I_r_OP, Eigen::Vector3d(x, 0, 0), kTol);
    EXPECT_EIGEN_NEAR(pb.I_v_P, Eigen::Vector3d(xd, 0, 0), kTol);
    EXPECT_EIGEN_NEAR(pb.I_a_P, Eigen::Vector3d(xdd, 0, 0), kTol);
  }
}

TEST(Examples, SpinningTopAngularVelocityComposes) {
  const Scene s = load("spinning_top");
  const double wp = param(s, "wp"), ws = param(s, "ws"), tilt = param(s, "tilt");
  const int top = frameOf(s, "top"), top2 = frameOf(s, "top''");
  Data d(s.model);
  for (double t : sampleTimes(s.model, 9)) {
    evaluate(s.model, d, t);
    const NodeState b = frameState(s.model, d, top), b2 = frameState(s.model, d, top2);
    // e_z'' after precession psi about z and nutation theta about x'.
    const Eigen::Vector3d ez2 = rotZ(wp * t) * rotX(tilt) * Eigen::Vector3d::UnitZ();
    EXPECT_EIGEN_NEAR(b2.R_IN.col(2), ez2, kTol);
    EXPECT_EIGEN_NEAR(b.I_omega_IN, Eigen::Vector3d(wp * Eigen::Vector3d::UnitZ() + ws * ez2),
                      kTol);
    // I_omega_IC = I_omega_IB + I_omega_BC with B = top'' and C = top.
    EXPECT_EIGEN_NEAR(b.I_omega_IN, Eigen::Vector3d(b2.I_omega_IN + ws * b2.R_IN.col(2)), kTol);
    // Steady precession: alpha = (wp e_z) x (ws e_z'').
    EXPECT_EIGEN_NEAR(b.I_alpha_IN,
                      Eigen::Vector3d((wp * Eigen::Vector3d::UnitZ()).cross(ws * ez2)), kTol);
  }
}

// Standard Denavit-Hartenberg transform Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d dh(double theta, double d, double a, double alpha) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0, 0, d));
  T.translate(Eigen::Vector3d(a, 0, 0));
  T.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return T;
}

TEST(Examples, SpatialArmToolPoseIsDhProductAndJacobianGivesVelocity) {
  const Scene s = load("spatial_arm");
  const double d1 = param(s, "d1"), a2 = param(s, "a2"), a3 = param(s, "a3"), d4 = param(s, "d4"),
               d5 = param(s, "d5"), d6 = param(s, "d6");
  const int tool = frameOf(s, "tool"), E = pointOf(s, "E");
  const double dd[6] = {d1, 0, 0, d4, d5, d6};
  const double aa[6] = {0, a2, a3, 0, 0, 0};
  const double alpha[6] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  Data d(s.model);
  for (double t : sampleTimes(s.model, 9)) {
    evaluate(s.model, d, t);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    Eigen::VectorXd qd = Eigen::VectorXd::Zero(Eigen::Index(s.model.coordinates.size()));
    for (int i = 0; i < 6; ++i) {
      const std::string name = "q" + std::to_string(i + 1);
      T = T * dh(coordinate(s, d, name).v, dd[i], aa[i], alpha[i]);
      qd(s.model.coordinateIndex(name)) = coordinate(s, d, name).d;
    }
    const NodeState f = frameState(s.model, d, tool);
    EXPECT_EIGEN_NEAR(f.I_r_ON, T.translation(), kTol) << "t = " << t;
    EXPECT_EIGEN_NEAR(f.R_IN, T.linear(), kTol) << "t = " << t;
    const Eigen::Matrix3Xd J = pointJacobian(s.model, d, tool, Eigen::Vector3d::Zero());
    EXPECT_EIGEN_NEAR(Eigen::Vector3d(J * qd), pointState(s.model, d, E).I_v_P, kTol);
    const auto Jf = frameJacobian(s.model, d, tool);
    EXPECT_EIGEN_NEAR(Eigen::Vector3d(Jf.topRows<3>() * qd), f.I_omega_IN, kTol);
  }
}

TEST(Examples, QuadrotorRotorAngularVelocityComposes) {
  const Scene s = load("quadrotor");
  const double spin = param(s, "spin");
  const int body = frameOf(s, "body");
  Data d(s.model);
  for (double t : sampleTimes(s.model, 9)) {
    evaluate(s.model, d, t);
    const NodeState b = frameState(s.model, d, body);
    const Eigen::Vector3d q(coordinate(s, d, "yaw").v, coordinate(s, d, "pitch").v,
                            coordinate(s, d, "roll").v);
    const Eigen::Vector3d qd(coordinate(s, d, "yaw").d, coordinate(s, d, "pitch").d,
                             coordinate(s, d, "roll").d);
    EXPECT_EIGEN_NEAR(b.R_IN, eulerToRotation(kTaitBryanZyx, q), kTol);
    EXPECT_EIGEN_NEAR(b.I_omega_IN,
                      eulerRatesToAngularVelocity(kTaitBryanZyx, q, qd, ExpressedIn::Inertial),
                      kTol);
    const double w = 0.7;
    EXPECT_EIGEN_NEAR(b.I_v_N,
                      Eigen::Vector3d(1.5 * w * std::cos(w * t), 1.5 * w * std::cos(2 * w * t),
                                      0.15 * w * std::cos(w * t)),
                      kTol);
    for (int k = 1; k <= 4; ++k) {
      const NodeState rotor = frameState(s.model, d, frameOf(s, "rotor" + std::to_string(k)));
      const double rel = (k % 2 == 1 ? spin : -spin);
      EXPECT_EIGEN_NEAR(rotor.I_omega_IN,
                        Eigen::Vector3d(b.I_omega_IN + b.R_IN * Eigen::Vector3d(0, 0, rel)), kTol)
          << "rotor " << k << " t = " << t;
    }
  }
}

// In step k = floor(t / T) the stance foot (F_A in even steps, F_B in odd ones) stands still at
// (k s, 0), s = 2 L sin(beta), and is its shin's instantaneous centre of rotation.
TEST(Examples, LeggedWalkerStanceFootIsPivot) {
  const Scene s = load("legged_walker");
  const double T = param(s, "T"), L = param(s, "L"), beta = param(s, "beta");
  const double step = 2 * L * std::sin(beta);
  const int FA = pointOf(s, "FA"), FB = pointOf(s, "FB");
  const int shinA = frameOf(s, "shinA"), shinB = frameOf(s, "shinB");
  Data d(s.model);
  int checked = 0;
  for (int k = 0; double(k) * T < s.model.end_time - 1e-9; ++k) {
    for (double tau : {0.1, 0.35, 0.6, 0.9}) {
      const double t = (k + tau) * T;
      evaluate(s.model, d, t);
      const bool a_stands = k % 2 == 0;
      const int foot = a_stands ? FA : FB, shin = a_stands ? shinA : shinB;
      const PointState p = pointState(s.model, d, foot);
      EXPECT_EIGEN_NEAR(p.I_r_OP, Eigen::Vector3d(k * step, 0, 0), kTol) << "t = " << t;
      EXPECT_EIGEN_NEAR(p.I_v_P, Eigen::Vector3d::Zero(), kTol) << "t = " << t;
      const Icr icr = planarIcr(frameState(s.model, d, shin));
      ASSERT_FALSE(icr.at_infinity);
      EXPECT_EIGEN_NEAR(icr.I_r_OC, p.I_r_OP, kTol) << "t = " << t;
      ++checked;
    }
  }
  EXPECT_GE(checked, 20);
}

TEST(Examples, WheelInRingRimPointTracesTheDeltoid) {
  // R = 3 r inside: psi = -r / (R - r) phi = w t / 2, and the rim point P starting at the
  // contact (R, 0) is at (R - r) e(psi) + r (cos 2 psi, -sin 2 psi), a hypocycloid with three
  // cusps; the contact point is the ICR.
  const Scene s = load("wheel_in_ring");
  const double R = param(s, "R"), r = param(s, "r"), w = param(s, "w");
  ASSERT_NEAR(R, 3 * r, 1e-15);
  Data d(s.model);
  for (const double t : {0.0, 1.0, 2.5, 4.1, 6.0}) {
    evaluate(s.model, d, t);
    const double psi = r / (R - r) * w * t, psid = r / (R - r) * w;
    const PointState p = pointState(s.model, d, pointOf(s, "P"));
    EXPECT_EIGEN_NEAR(p.I_r_OP,
                      Eigen::Vector3d((R - r) * std::cos(psi) + r * std::cos(2 * psi),
                                      (R - r) * std::sin(psi) - r * std::sin(2 * psi), 0),
                      kTol);
    EXPECT_EIGEN_NEAR(
        p.I_v_P,
        psid * Eigen::Vector3d(-(R - r) * std::sin(psi) - 2 * r * std::sin(2 * psi),
                               (R - r) * std::cos(psi) - 2 * r * std::cos(2 * psi), 0),
        kTol);
    const Icr icr = planarIcr(frameState(s.model, d, frameOf(s, "W")));
    ASSERT_FALSE(icr.at_infinity || icr.at_rest);
    EXPECT_EIGEN_NEAR(icr.I_r_OC, Eigen::Vector3d(R * std::cos(psi), R * std::sin(psi), 0), kTol);
  }
}

TEST(Examples, WheelOnCircleRimPointTracesTheEpicycloid) {
  // R = 2 r outside: psi = r / (R + r) phi = w t / 3; P starts at the contact (R, 0).
  const Scene s = load("wheel_on_circle");
  const double R = param(s, "R"), r = param(s, "r"), w = param(s, "w");
  Data d(s.model);
  for (const double t : {0.0, 1.0, 1.5, 4.4, 6.0}) {
    evaluate(s.model, d, t);
    const double psi = r / (R + r) * w * t, k = (R + r) / r;
    const PointState p = pointState(s.model, d, pointOf(s, "P"));
    EXPECT_EIGEN_NEAR(p.I_r_OP,
                      Eigen::Vector3d((R + r) * std::cos(psi) - r * std::cos(k * psi),
                                      (R + r) * std::sin(psi) - r * std::sin(k * psi), 0),
                      kTol);
  }
}

TEST(Examples, AckermannIcrOnTheRearAxleLineAndWheelVelocitiesPerpendicular) {
  // Constant steering: the ICR is fixed at the origin (the scene starts the car at
  // (0, -L / tan(delta))), on the rear axle line, and every wheel moves perpendicular to its
  // line from the ICR; the front wheels' angles satisfy cot(delta_r) - cot(delta_l) = w / L.
  const Scene s = load("ackermann");
  const double L = param(s, "L"), w = param(s, "w");
  Data d(s.model);
  for (const double t : {0.0, 1.4, 3.0, 6.0}) {
    evaluate(s.model, d, t);
    const NodeState car = frameState(s.model, d, frameOf(s, "car"));
    const Icr icr = planarIcr(car);
    ASSERT_FALSE(icr.at_infinity || icr.at_rest);
    EXPECT_EIGEN_NEAR(icr.I_r_OC, Eigen::Vector3d::Zero(), kTol);
    EXPECT_NEAR(car.R_IN.col(0).dot(icr.I_r_OC - car.I_r_ON), 0.0, kTol);  // rear axle line
    for (const char* wheel : {"RL", "RR", "FL", "FR"}) {
      const PointState p = pointState(s.model, d, pointOf(s, wheel));
      EXPECT_NEAR(p.I_v_P.dot(p.I_r_OP - icr.I_r_OC), 0.0, kTol) << wheel;
    }
    const double dl = coordinate(s, d, "delta_l").v, dr = coordinate(s, d, "delta_r").v;
    EXPECT_NEAR(1 / std::tan(dr) - 1 / std::tan(dl), w / L, kTol);
  }
}

TEST(Examples, ThreeLinkVelocitiesChainLinkByLink) {
  // v_Q = v_P + omega_F2 x r_PQ, v_E = v_Q + omega_F3 x r_QE, and the closed form of the
  // tip: v_E = sum_i (sum_{j<=i} theta_j') e_z x (a_i e(theta_1 + ... + theta_i)).
  const Scene s = load("three_link");
  const double a[3] = {param(s, "a1"), param(s, "a2"), param(s, "a3")};
  Data d(s.model);
  for (const double t : {0.0, 0.6, 2.2, 4.0}) {
    evaluate(s.model, d, t);
    const PointState p1 = pointState(s.model, d, pointOf(s, "P"));
    const PointState p2 = pointState(s.model, d, pointOf(s, "Q"));
    const PointState p3 = pointState(s.model, d, pointOf(s, "E"));
    const NodeState f2 = frameState(s.model, d, frameOf(s, "F2"));
    const NodeState f3 = frameState(s.model, d, frameOf(s, "F3"));
    EXPECT_EIGEN_NEAR(p2.I_v_P, p1.I_v_P + f2.I_omega_IN.cross(p2.I_r_OP - p1.I_r_OP), kTol);
    EXPECT_EIGEN_NEAR(p3.I_v_P, p2.I_v_P + f3.I_omega_IN.cross(p3.I_r_OP - p2.I_r_OP), kTol);
    double angle = 0, rate = 0;
    Eigen::Vector3d r = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
    const char* names[3] = {"theta1", "theta2", "theta3"};
    for (int i = 0; i < 3; ++i) {
      angle += coordinate(s, d, names[i]).v;
      rate += coordinate(s, d, names[i]).d;
      r += a[i] * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
      v += rate * a[i] * Eigen::Vector3d(-std::sin(angle), std::cos(angle), 0);
    }
    EXPECT_EIGEN_NEAR(p3.I_r_OP, r, kTol);
    EXPECT_EIGEN_NEAR(p3.I_v_P, v, kTol);
  }
}

// The seed's one link scripted to swing: the torque it needs (RNEA, what the picture draws) is
// tau_1 = (I_C + m1 (a1/2)^2) theta'' + m1 g (a1/2) cos(theta).
TEST(Examples, OneLinkTorqueIsTheInverseDynamicsOfItsSwing) {
  const Scene s = load("one_link_torque");
  const double a1 = param(s, "a1"), m1 = param(s, "m1"), g = 9.81;
  const double I_O = m1 * a1 * a1 / 12.0 + m1 * a1 * a1 / 4.0;
  Data d(s.model);
  DynamicsData dd(s.model);
  for (double t : sampleTimes(s.model, 9)) {
    evaluate(s.model, d, t);
    const Jet th = d.q[0];
    Eigen::VectorXd q(1), qd(1), qdd(1);
    q << th.v;
    qd << th.d;
    qdd << th.dd;
    EXPECT_NEAR(rnea(s.model, dd, q, qd, qdd)(0), I_O * th.dd + m1 * g * 0.5 * a1 * std::cos(th.v),
                1e-12)
        << t;
  }
}

// PD with gravity compensation: the arm, released hanging, follows the ghosted reference.
TEST(Examples, TwoLinkPdFollowsItsReference) {
  const Scene s = load("two_link_pd");
  Data d(s.model);
  evaluate(s.model, d, 0.0);
  EXPECT_GT(std::abs(d.q[0].v - d.q[2].v), 1.0);  // starts far from the reference
  for (const double t : {3.0, 6.0, 10.0}) {
    evaluate(s.model, d, t);
    EXPECT_LT(std::abs(d.q[0].v - d.q[2].v), 0.03) << t;
    EXPECT_LT(std::abs(d.q[1].v - d.q[3].v), 0.03) << t;
  }
}

}  // namespace
}  // namespace kinviz
