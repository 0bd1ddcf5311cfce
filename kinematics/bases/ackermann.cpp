#include "kinematics/bases/ackermann.hpp"

namespace kinviz {

AckermannMotion ackermannMotion(double wheelbase, double track, double wheel_radius, Jet v,
                                Jet delta) {
  const double L = wheelbase, half = 0.5 * track;
  AckermannMotion m;
  m.omega = (1.0 / L) * (v * tan(delta));
  const Jet s = sin(delta), c = cos(delta);
  // tan(delta_left) = L / (R - w/2) = L sin(delta) / (L cos(delta) - (w/2) sin(delta)).
  m.steer_left = atan2(L * s, L * c - half * s);
  m.steer_right = atan2(L * s, L * c + half * s);
  // A wheel centre at (x_w, y_w) of the base moves at (v - omega y_w, omega x_w), parallel to
  // its heading (cos(delta_w), sin(delta_w)); its speed is the projection on that heading.
  const Jet rear_left = v - half * m.omega, rear_right = v + half * m.omega;
  const Jet front_left = rear_left * cos(m.steer_left) + L * (m.omega * sin(m.steer_left));
  const Jet front_right = rear_right * cos(m.steer_right) + L * (m.omega * sin(m.steer_right));
  const double k = 1.0 / wheel_radius;
  m.wheel_rate[0] = k * rear_left;
  m.wheel_rate[1] = k * rear_right;
  m.wheel_rate[2] = k * front_left;
  m.wheel_rate[3] = k * front_right;
  return m;
}

}  // namespace kinviz
