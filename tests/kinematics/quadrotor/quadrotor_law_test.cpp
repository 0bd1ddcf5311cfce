// Quadrotor inputs written in the scene: every name reads the state it documents, the built-in
// functions against their closed forms, the examples' laws (hover an equilibrium, the step
// settling, the flip turning once), the laws of quadrotor_step and quadrotor_flip against the
// same controllers written in C++ here (the oracle), and the errors of bad laws.
#include "kinematics/quadrotor/quadrotor_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/quadrotor/quadrotor_flight.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/spatial/euler.hpp"
#include "kinematics/spatial/rotation.hpp"

namespace kinviz {
namespace {

Scene load(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

const std::string kFrame =
    "show: {planar: false}\n"
    "frames:\n  - {name: body, joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, "
    "pitch, roll]}}\n";

std::string error(const std::string& yaml) {
  try {
    parseScene(yaml, "q.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

QuadrotorState randomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  QuadrotorState s;
  s.position = Eigen::Vector3d(u(rng), u(rng), u(rng));
  s.velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
  s.attitude = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  s.omega = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 3.0;
  return s;
}

// The four inputs of a scene whose quadrotor reads `rotors`, at (t, s).
Eigen::Vector4d read(const Scene& scene, double t, const QuadrotorState& s) {
  const QuadrotorSpec& q = scene.model.quadrotors.at(0);
  const EulerSequence seq = EulerSequence::fromName(q.sequence);
  QuadrotorLawState law(q.body, seq, q.law);
  law.demanded(t, s);
  return law.inputs();
}

std::string rotors(const std::string& a, const std::string& b, const std::string& c,
                   const std::string& d) {
  return kFrame +
         "quadrotors:\n  - frame: body\n    mass: 0.7\n    inertia: [1e-3, 2e-3, 2.5e-3]\n" +
         "    rotors: [\"" + a + "\", \"" + b + "\", \"" + c + "\", \"" + d + "\"]\n";
}

TEST(QuadrotorLaw, NamesReadTheStateTheyDocument) {
  std::mt19937 rng(3);
  const Scene p = parseScene(rotors("x + 10*y + 100*z", "x_dot + 10*y_dot + 100*z_dot",
                                    "omega_x + 10*omega_y + 100*omega_z",
                                    "mass + 10*gravity + 100*Ixx + 1000*Iyy + 10000*Izz"),
                             "q.yaml");
  const Scene a = parseScene(rotors("yaw", "pitch", "roll", "yaw_dot"), "q.yaml");
  const Scene b = parseScene(rotors("pitch_dot", "roll_dot", "R13", "R21"), "q.yaml");
  for (int trial = 0; trial < 20; ++trial) {
    const QuadrotorState s = randomState(rng);
    const Eigen::Vector4d v = read(p, 0.0, s);
    EXPECT_EQ(v(0), s.position.x() + 10 * s.position.y() + 100 * s.position.z());
    EXPECT_EQ(v(1), s.velocity.x() + 10 * s.velocity.y() + 100 * s.velocity.z());
    EXPECT_EQ(v(2), s.omega.x() + 10 * s.omega.y() + 100 * s.omega.z());
    EXPECT_EQ(v(3), 0.7 + 10 * 9.81 + 100 * 1e-3 + 1000 * 2e-3 + 10000 * 2.5e-3);
    // The angles give R back; their rates give B_omega back through E(angles).
    const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
    const Eigen::Vector4d e = read(a, 0.0, s), f = read(b, 0.0, s);
    const Eigen::Vector3d angles(e(0), e(1), e(2)), rates(e(3), f(0), f(1));
    EXPECT_LT((eulerToRotation(kTaitBryanZyx, angles) - R).norm(), 1e-14);
    EXPECT_LT(
        (eulerRatesToAngularVelocity(kTaitBryanZyx, angles, rates, ExpressedIn::Body) - s.omega)
            .norm(),
        1e-12);
    EXPECT_EQ(f(2), R(0, 2));
    EXPECT_EQ(f(3), R(1, 0));
  }
}

TEST(QuadrotorLaw, FunctionsAgainstTheirClosedForms) {
  // attitude_error: 1/2 vee(R_d^T R - R^T R_d) with R_d of the angles; dot and ddot of t^3 and of
  // a `let` name that depends on t alone.
  const Scene s =
      parseScene(kFrame +
                     "parameters: {a: 0.3}\nquadrotors:\n  - frame: body\n    let: {r: \"a*t^3\", "
                     "w: \"2*r + sin(t)\"}\n    rotors: [\"attitude_error(x, 0.4, -0.2, t)\", "
                     "\"attitude_error(z, 0.4, -0.2, t)\", \"dot(w)\", \"ddot(w) + dot(a*t^3)\"]\n",
                 "q.yaml");
  std::mt19937 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const QuadrotorState st = randomState(rng);
    const double t = 0.37 * trial - 2.0;
    const Eigen::Vector4d v = read(s, t, st);
    const Eigen::Matrix3d R = st.attitude.toRotationMatrix();
    const Eigen::Matrix3d R_d = eulerToRotation(kTaitBryanZyx, Eigen::Vector3d(0.4, -0.2, t));
    const Eigen::Matrix3d S = R_d.transpose() * R - R.transpose() * R_d;
    EXPECT_NEAR(v(0), 0.5 * S(2, 1), 1e-15);
    EXPECT_NEAR(v(1), 0.5 * S(1, 0), 1e-15);
    EXPECT_NEAR(v(2), 2 * 0.9 * t * t + std::cos(t), 1e-13);
    EXPECT_NEAR(v(3), 2 * 1.8 * t - std::sin(t) + 0.9 * t * t, 1e-13);
  }
}

TEST(QuadrotorLaw, HoverThrustsSumToTheWeightAndTheStateStaysPut) {
  const Scene s = load("quadrotor_hover");
  const Model& m = s.model;
  ASSERT_EQ(m.quadrotors.size(), 1u);
  const QuadrotorSpec& q = m.quadrotors[0];
  const double weight = q.body.mass * q.body.gravity.norm();
  const EulerSequence seq = EulerSequence::fromName(q.sequence);
  QuadrotorLawState law(q.body, seq, q.law);
  const RotorThrusts f = law.demanded(0.0, q.initial);
  EXPECT_NEAR(f.sum(), weight, 1e-12);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(f(i), weight / 4, 1e-12);
  const QuadrotorAccelerations a = quadrotorAccelerations(q.body, q.initial, f);
  EXPECT_LT(a.acceleration.norm(), 1e-12);
  EXPECT_LT(a.omega_dot.norm(), 1e-12);
  Data data(m);
  for (const double t : {1.0, 4.0, 10.0}) {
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

TEST(QuadrotorLaw, PositionStepSettles) {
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
  std::printf("step: |r - r_d| %.1e m and |v| %.1e m/s after 5 s, overshoot %.1e m\n",
              (end.position - goal).norm(), end.velocity.norm(), overshoot);
  EXPECT_LT((end.position - goal).norm(), 2e-3);  // 0.2 % of the 1.1 m step
  EXPECT_LT(end.velocity.norm(), 3e-3);
  EXPECT_LT(overshoot, 0.01);  // critically damped: (almost) no overshoot
  // Before the step it hovers.
  EXPECT_LT((quadrotorState(m, data, 0, 0.99).position - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
}

TEST(QuadrotorLaw, FlipTurnsOnceAndRecovers) {
  const Scene s = load("quadrotor_flip");
  const Model& m = s.model;
  Data data(m);
  // Upside down half way through the flip, level again after it, back at the hover point.
  const QuadrotorState mid = quadrotorState(m, data, 0, 1.25);
  EXPECT_LT(mid.attitude.toRotationMatrix()(2, 2), -0.9) << "z_B should point down mid-flip";
  const QuadrotorState end = quadrotorState(m, data, 0, 5.0);
  EXPECT_GT(end.attitude.toRotationMatrix()(2, 2), 0.9999);
  double lowest = 10.0, most = 0.0;
  for (double t = 1.0; t <= 5.0; t += 0.01) {
    evaluate(m, data, t);
    lowest = std::min(lowest, data.q[2].v);
    most = std::max(most, data.quadrotors[0].thrust.maxCoeff());
  }
  const double back = (end.position - Eigen::Vector3d(0, 0, 1.5)).norm();
  std::printf("flip: lowest %.3f m (from 1.5), back within %.1e m at 5 s, largest thrust %.2f N\n",
              lowest, back, most);
  EXPECT_GT(lowest, 0.5);
  EXPECT_LT(back, 0.02);
  EXPECT_EQ(most, 2.5);  // the cap of the scene (max_thrust) is reached, and holds
}

// The oracle: the controllers of quadrotor_step and quadrotor_flip written in C++, the desired
// attitude built from z_d = F / |F| and x_d in the x-z plane (not from angles), flown by RK4 on
// the same grid.
RotorThrusts oracle(const QuadrotorBody& b, double t, const QuadrotorState& s, bool flip) {
  const double kp = 4, kd = 4, kR = flip ? 196 : 144, kw = flip ? 28 : 24;
  const double g = 9.81;
  const auto sign = [](double v) { return double((v > 0) - (v < 0)); };
  const Eigen::Vector3d r_d =
      flip ? Eigen::Vector3d(0, 0, 1.5)
           : Eigen::Vector3d(0.5 + 0.5 * sign(t - 1), 0, 1.25 + 0.25 * sign(t - 1));
  const Eigen::Vector3d F =
      b.mass * (-kp * (s.position - r_d) - kd * s.velocity + Eigen::Vector3d(0, 0, g));
  const Eigen::Vector3d z_d = F.normalized();
  const Eigen::Vector3d x_d = Eigen::Vector3d::UnitY().cross(z_d).normalized();
  Eigen::Matrix3d R_d;
  R_d << x_d, z_d.cross(x_d), z_d;
  const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
  double u1 = F.dot(R.col(2));
  Eigen::Vector3d w_d = Eigen::Vector3d::Zero(), wdot_d = Eigen::Vector3d::Zero();
  if (flip) {
    const double c = std::clamp((t - 1) / 0.5, 0.0, 1.0);
    const double turn = 2 * M_PI * c * c * c * (10 - 15 * c + 6 * c * c);
    const bool inside = c > 0 && c < 1;
    w_d.x() = inside ? 2 * M_PI * 30 * c * c * (1 - c) * (1 - c) / 0.5 : 0.0;
    wdot_d.x() = inside ? 2 * M_PI * 60 * c * (1 - 3 * c + 2 * c * c) / 0.25 : 0.0;
    R_d = R_d * Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitX()).toRotationMatrix();
    u1 = std::max(u1, inside ? 0.7 * b.mass * g : 0.0);
  }
  const Eigen::Vector3d e_R = 0.5 * vee(R_d.transpose() * R - R.transpose() * R_d);
  const Eigen::Matrix3d& I = b.inertia;
  const Eigen::Vector3d u2 =
      I * (-kR * e_R - kw * (s.omega - w_d) + wdot_d) + s.omega.cross(I * s.omega);
  return capThrusts(b, unmix(b, {u1, u2}));
}

void expectSameFlight(const std::string& name, bool flip, double t_end) {
  const Scene scene = load(name);
  const Model& m = scene.model;
  const QuadrotorSpec& q = m.quadrotors[0];
  const QuadrotorInput law = [&](double t, const QuadrotorState& s) {
    return oracle(q.body, t, s, flip);
  };
  Data data(m);
  double worst = 0.0;
  QuadrotorState s = q.initial;
  const double h = m.simulation_step;
  long k = 0;
  for (double t = 0.5; t <= t_end; t += 0.5) {
    const long goal = long(std::floor(t / h));
    for (; k < goal; ++k) stepQuadrotor(q.body, law, double(k) * h, h, s);
    QuadrotorState at = s;
    if (t - double(k) * h != 0.0) stepQuadrotor(q.body, law, double(k) * h, t - double(k) * h, at);
    const QuadrotorState sc = quadrotorState(m, data, 0, t);
    worst =
        std::max({worst, (sc.position - at.position).norm(), (sc.velocity - at.velocity).norm(),
                  sc.attitude.angularDistance(at.attitude), (sc.omega - at.omega).norm() * 0.1});
  }
  std::printf("%s: the scene's law and the C++ oracle differ by %.1e at most\n", name.c_str(),
              worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(QuadrotorLaw, StepLawEqualsItsCppOracle) {
  expectSameFlight("quadrotor_step", false, 6.0);
}
TEST(QuadrotorLaw, FlipLawEqualsItsCppOracle) {
  expectSameFlight("quadrotor_flip", true, 5.0);
}

TEST(QuadrotorLaw, BadLawsAreErrorsAtTheirPlace) {
  const std::string q = kFrame + "quadrotors:\n  - frame: body\n";
  EXPECT_EQ(error(q + "    thrust: \"mass*gravity + z_dott\"\n"),
            "q.yaml:6:29: in quadrotor thrust 'mass*gravity + z_dott': unknown name 'z_dott' (did "
            "you mean 'z_dot'?)");
  EXPECT_EQ(error(q + "    thrust: \"1\"\n    torque: [0, \"dot(z)\", 0]\n"),
            "q.yaml:7:22: in quadrotor torque y 'dot(z)': argument 1 of dot(expression of t) "
            "must depend on t and the parameters only (it is differentiated in time)");
  EXPECT_EQ(error(q + "    let: {e: \"x + t\", w: \"dot(e)\"}\n    thrust: \"w\"\n"),
            "q.yaml:6:11: quadrotor let name 'e' is reserved (t is time, pi, e and deg are "
            "constants); choose another name");
  EXPECT_NE(error(q + "    let: {v: \"x + t\", w: \"dot(v)\"}\n    thrust: \"w\"\n")
                .find("must depend on t and the parameters only"),
            std::string::npos);
  EXPECT_EQ(error(q + "    let: {w: \"dot(v)\", v: \"t\"}\n    thrust: \"w\"\n"),
            "q.yaml:6:19: in quadrotor let w 'dot(v)': unknown name 'v', expected t, pi, e, a "
            "scene parameter, a coordinate of the quadrotor or its rate NAME_dot, omega_x, "
            "omega_y, omega_z, R11 ... R33, mass, gravity, Ixx, Iyy, Izz, a 'let' name or a "
            "function call");
  EXPECT_EQ(error(q + "    let: {pitch: \"1\"}\n    thrust: \"1\"\n"),
            "q.yaml:6:11: quadrotor let name 'pitch' is already a name of quadrotor inputs (the "
            "state, the body or an earlier let); choose another name");
  EXPECT_NE(error(q + "    thrust: \"attitude_error(w, 0, 0, 0)\"\n").find("is not a body axis"),
            std::string::npos);
  EXPECT_NE(error(q + "    thrust: \"attitude_error(x, 0, 0)\"\n").find("takes 4 arguments"),
            std::string::npos);
  // A law that is fine: time-only lets may be differentiated.
  EXPECT_EQ(error(q + "    let: {v: \"t^2\", w: \"3*v\"}\n    thrust: \"ddot(w)*mass\"\n"),
            "no error");
}

TEST(QuadrotorLaw, NonFiniteInputsAreErrorsWhenFlown) {
  const Scene s =
      parseScene(kFrame + "quadrotors:\n  - frame: body\n    thrust: \"log(z)\"\n", "q.yaml");
  Data data(s.model);
  try {
    evaluate(s.model, data, 1.0);
    FAIL() << "no error";
  } catch (const EvaluationError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("q.yaml:6:14: quadrotor 'body' thrust is not a finite "
                                          "number at t = 0 s",
                                          0),
              0u)
        << e.what();
  }
}

}  // namespace
}  // namespace kinviz
