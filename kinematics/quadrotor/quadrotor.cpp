#include "kinematics/quadrotor/quadrotor.hpp"

#include <cmath>

#include "kinematics/dynamics/fixed_step.hpp"

namespace kinviz {

namespace {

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

RotorThrusts capThrusts(const QuadrotorBody& body, const RotorThrusts& f) {
  RotorThrusts out = f.cwiseMax(0.0);
  if (body.max_thrust) out = out.cwiseMin(*body.max_thrust);
  return out;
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

void stepQuadrotor(const QuadrotorBody& body, const QuadrotorInput& input, double t, double h,
                   QuadrotorState& s) {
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
    const QuadrotorAccelerations a = quadrotorAccelerations(body, x, input(time, x));
    // qdot = 1/2 q (0, omega).
    const Eigen::Quaterniond w(0.0, x.omega.x(), x.omega.y(), x.omega.z());
    const Eigen::Quaterniond qd = x.attitude * w;
    Vec d;
    d << x.velocity, a.acceleration, 0.5 * qd.w(), 0.5 * qd.vec(), a.omega_dot;
    return d;
  };
  s = unpack(rk4Step(rate, t, pack(s), h));
  s.attitude.normalize();
}

}  // namespace kinviz
