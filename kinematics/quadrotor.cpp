#include "kinematics/quadrotor.hpp"

#include <cmath>

namespace kinviz {

namespace {

Eigen::Vector3d vee(const Eigen::Matrix3d& S) {
  return {S(2, 1), S(0, 2), S(1, 0)};
}

Eigen::Matrix3d rotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

// The mixing matrix [u1; u2] = A f.
Eigen::Matrix4d mixing(const QuadrotorBody& b) {
  const double L = b.arm, g = b.drag;
  Eigen::Matrix4d A;
  A << 1, 1, 1, 1,  //
      0, L, 0, -L,  //
      -L, 0, L, 0,  //
      g, -g, g, -g;
  return A;
}

}  // namespace

ThrustAndMoment mix(const QuadrotorBody& body, const RotorThrusts& f) {
  const Eigen::Vector4d u = mixing(body) * f;
  return {u(0), u.tail<3>()};
}

RotorThrusts unmix(const QuadrotorBody& body, const ThrustAndMoment& u) {
  // A^-1 in closed form: f = u1/4 + ... (A has orthogonal rows).
  const double L = body.arm, g = body.drag;
  RotorThrusts f;
  f(0) = u.u1 / 4 - u.u2.y() / (2 * L) + u.u2.z() / (4 * g);
  f(1) = u.u1 / 4 + u.u2.x() / (2 * L) - u.u2.z() / (4 * g);
  f(2) = u.u1 / 4 + u.u2.y() / (2 * L) + u.u2.z() / (4 * g);
  f(3) = u.u1 / 4 - u.u2.x() / (2 * L) - u.u2.z() / (4 * g);
  return f;
}

QuadrotorAccelerations quadrotorAccelerations(const QuadrotorBody& body, const QuadrotorState& s,
                                              const RotorThrusts& f) {
  const ThrustAndMoment u = mix(body, f);
  const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
  QuadrotorAccelerations out;
  out.acceleration = body.gravity + R.col(2) * (u.u1 / body.mass);
  out.omega_dot = body.inertia.ldlt().solve(u.u2 - s.omega.cross(body.inertia * s.omega));
  return out;
}

RotorThrusts QuadrotorController::thrusts(const QuadrotorBody& body, double t,
                                          const QuadrotorState& s) const {
  const double kx = position_frequency * position_frequency;
  const double kv = 2.0 * damping * position_frequency;
  const double kR = attitude_frequency * attitude_frequency;
  const double kw = 2.0 * damping * attitude_frequency;
  Eigen::Vector3d r_d, v_d, a_d;
  for (int i = 0; i < 3; ++i) {
    const Jet p = position[std::size_t(i)].evaluate(t);
    r_d(i) = p.v;
    v_d(i) = p.d;
    a_d(i) = p.dd;
  }
  const double psi = yaw.evaluate(t).v;
  const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
  const Eigen::Vector3d F =
      body.mass * (-kx * (s.position - r_d) - kv * (s.velocity - v_d) + a_d - body.gravity);
  ThrustAndMoment u;
  u.u1 = F.dot(R.col(2));

  Eigen::Matrix3d R_d;
  Eigen::Vector3d w_d = Eigen::Vector3d::Zero(), wdot_d = Eigen::Vector3d::Zero();
  const double tau = flip_start ? (t - *flip_start) / flip_duration : -1.0;
  if (tau > 0.0 && tau < 1.0) {
    // A full turn about x: R_d = Rz(psi) Rx(2 pi s(tau)), s the quintic smooth step.
    const double s5 = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
    const double ds = 30 * tau * tau * (1 - tau) * (1 - tau) / flip_duration;
    const double dds = 60 * tau * (1 - 3 * tau + 2 * tau * tau) / (flip_duration * flip_duration);
    R_d = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix() * rotX(2 * M_PI * s5);
    w_d.x() = 2 * M_PI * ds;
    wdot_d.x() = 2 * M_PI * dds;
    u.u1 = std::max(u.u1, flip_thrust * body.mass * body.gravity.norm());
  } else {
    const Eigen::Vector3d z_d = F.normalized();
    const Eigen::Vector3d x_c(std::cos(psi), std::sin(psi), 0.0);
    const Eigen::Vector3d y_d = z_d.cross(x_c).normalized();
    R_d.col(0) = y_d.cross(z_d);
    R_d.col(1) = y_d;
    R_d.col(2) = z_d;
  }
  const Eigen::Matrix3d RtRd = R.transpose() * R_d;
  const Eigen::Vector3d e_R = 0.5 * vee(R_d.transpose() * R - RtRd);
  const Eigen::Vector3d e_w = s.omega - RtRd * w_d;
  const Eigen::Matrix3d& I = body.inertia;
  u.u2 = I * (-kR * e_R - kw * e_w - s.omega.cross(RtRd * w_d) + RtRd * wdot_d) +
         s.omega.cross(I * s.omega);
  return unmix(body, u).cwiseMax(0.0);
}

void stepQuadrotor(const QuadrotorBody& body, const QuadrotorController& control, double t,
                   double h, QuadrotorState& s) {
  // The state as a 13-vector: r, v, q (w, x, y, z), omega.
  using Vec = Eigen::Matrix<double, 13, 1>;
  const auto pack = [](const QuadrotorState& x) {
    Vec y;
    y << x.position, x.velocity, x.attitude.w(), x.attitude.vec(), x.omega;
    return y;
  };
  const auto unpack = [](const Vec& y) {
    QuadrotorState x;
    x.position = y.segment<3>(0);
    x.velocity = y.segment<3>(3);
    x.attitude = Eigen::Quaterniond(y(6), y(7), y(8), y(9));
    x.omega = y.segment<3>(10);
    return x;
  };
  const auto rate = [&](double time, const Vec& y) {
    QuadrotorState x = unpack(y);
    x.attitude.normalize();  // the stages leave the unit sphere by O(h^5)
    const QuadrotorAccelerations a =
        quadrotorAccelerations(body, x, control.thrusts(body, time, x));
    // qdot = 1/2 q (0, omega).
    const Eigen::Quaterniond w(0.0, x.omega.x(), x.omega.y(), x.omega.z());
    const Eigen::Quaterniond qd = x.attitude * w;
    Vec d;
    d << x.velocity, a.acceleration, 0.5 * qd.w(), 0.5 * qd.vec(), a.omega_dot;
    return d;
  };
  const Vec y = pack(s);
  const Vec k1 = rate(t, y);
  const Vec k2 = rate(t + 0.5 * h, y + 0.5 * h * k1);
  const Vec k3 = rate(t + 0.5 * h, y + 0.5 * h * k2);
  const Vec k4 = rate(t + h, y + h * k3);
  s = unpack(y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
  s.attitude.normalize();
}

}  // namespace kinviz
