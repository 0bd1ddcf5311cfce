#pragma once
// Ackermann steering of a car-like base: rear axle (the base's origin, x forward, y left),
// wheelbase L to the front axle, track w between the left and right wheels, wheel radius r.
// The inputs are the speed v of the rear axle's centre and the steering angle delta of a
// virtual wheel at the front axle's centre (the bicycle model's). The ICR lies on the rear axle
// line at the signed distance R = L / tan(delta) to the left of the rear axle's centre, and
// every wheel is steered perpendicular to the line from the ICR to it:
//   tan(delta_left) = L / (R - w/2),  tan(delta_right) = L / (R + w/2),
// so cot(delta_right) - cot(delta_left) = w / L (the Ackermann relation; left is the inner
// wheel of a left turn). Written as atan2(L sin delta, L cos delta -+ (w/2) sin delta), the
// angles are smooth through delta = 0 (straight ahead, R infinite).

#include "kinematics/motion/jet.hpp"

namespace kinviz {

/// The motion of a car-like base at one instant, exact in the inputs' jets.
struct AckermannMotion {
  Jet omega;                    ///< theta' = v tan(delta) / L
  Jet steer_left, steer_right;  ///< front wheel angles about z from the heading (rad)
  /// Spin rates (rad/s) of the rear left, rear right, front left, front right wheels: the
  /// wheel centre's speed along its heading over r.
  Jet wheel_rate[4];
};

/// The motion of a base with wheelbase L, track w and wheel radius r (all > 0) driven at speed
/// v with steering angle delta (|delta| < pi/2).
AckermannMotion ackermannMotion(double wheelbase, double track, double wheel_radius, Jet v,
                                Jet delta);

}  // namespace kinviz
