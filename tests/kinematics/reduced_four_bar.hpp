#pragma once
// The four-bar of four_bar_dynamics.yaml as one degree of freedom theta2, the other angles from
// the closed-form position analysis (C where the circles about B and D meet, on the branch of
// the assembly): with G = dq/dtheta2 (finite differences, oracle only), the reduced mass
// m = G^T M G and the generalized gravity force Q = -G^T g(q), Lagrange's equation is
//   m theta2'' + 1/2 m'(theta2) theta2'^2 = Q + tau2.
// A test oracle shared by loop_dynamics_test and loop_inverse_dynamics_test.

#include <Eigen/Core>
#include <cmath>

namespace kinviz {

struct ReducedFourBar {
  double a = 0.4, b = 1.0, c = 0.8, d = 1.0;
  double branch = 1.0;  // which of the two intersections

  // C, where the circles about B (radius b) and D (radius c) meet, at theta2.
  Eigen::Vector2d C(double th2) const {
    const Eigen::Vector2d B(a * std::cos(th2), a * std::sin(th2)), D(d, 0.0);
    const Eigen::Vector2d BD = D - B;
    const double L = BD.norm();
    const double x = (b * b - c * c + L * L) / (2 * L), h = std::sqrt(b * b - x * x);
    const Eigen::Vector2d e = BD / L, n(-e.y(), e.x());
    return B + x * e + branch * h * n;
  }

  // q = (theta2, theta3 relative to the crank, theta4) at theta2.
  Eigen::Vector3d q(double th2) const {
    const Eigen::Vector2d B(a * std::cos(th2), a * std::sin(th2)), D(d, 0.0);
    const Eigen::Vector2d P = C(th2);
    const double phi3 = std::atan2(P.y() - B.y(), P.x() - B.x());
    const double phi4 = std::atan2(P.y() - D.y(), P.x() - D.x());
    return {th2, std::remainder(phi3 - th2, 2 * M_PI), phi4};
  }
  Eigen::Vector3d G(double th2) const {
    const double e = 1e-3;
    return (q(th2 - 2 * e) - 8 * q(th2 - e) + 8 * q(th2 + e) - q(th2 + 2 * e)) / (12 * e);
  }
};

}  // namespace kinviz
