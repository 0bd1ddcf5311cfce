#include "kinematics/graphical/curvature.hpp"

#include <cmath>

#include "kinematics/algorithm/icr.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz {

namespace {

Eigen::Vector3d planar(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), 0.0};
}

}  // namespace

BodyCurvature bodyCurvature(const Model& model, const Data& data, int frame,
                            const std::vector<int>& points) {
  BodyCurvature out;
  const NodeState B = frameState(model, data, frame);
  const Icr icr = planarIcr(B);
  if (icr.at_rest || icr.at_infinity) return out;
  out.turning = true;
  const double w = B.I_omega_IN.z(), alpha = B.I_alpha_IN.z(), w2 = w * w;
  // Everything in the plane z = 0 of the body's origin's projection.
  const Eigen::Vector3d P = planar(icr.I_r_OC);
  const auto bodyAccel = [&](const Eigen::Vector3d& I_r) {
    const Eigen::Vector3d r = planar(I_r - B.I_r_ON);
    return planar(B.I_a_N + B.I_alpha_IN.cross(r) + B.I_omega_IN.cross(B.I_omega_IN.cross(r)));
  };
  out.I_r_OP = P;
  out.I_a_P = bodyAccel(P);
  // a_Q = a_P + alpha z x r - omega^2 r = 0 for r = Q - P: [-w2, -alpha; alpha, -w2] r = -a_P.
  const double det = w2 * w2 + alpha * alpha;
  out.has_acceleration_pole = det > 0.0;
  if (out.has_acceleration_pole) {
    const Eigen::Vector3d& a = out.I_a_P;
    const Eigen::Vector3d r((-w2 * -a.x() + alpha * -a.y()) / det,
                            (-alpha * -a.x() - w2 * -a.y()) / det, 0.0);
    out.I_r_OQ = P + r;
  }
  out.inflection_centre = P + out.I_a_P / (2.0 * w2);
  out.inflection_diameter = out.I_a_P.norm() / w2;
  out.has_bresse = alpha != 0.0;
  if (out.has_bresse) {
    out.bresse_centre = P + Eigen::Vector3d(-out.I_a_P.y(), out.I_a_P.x(), 0.0) / (2.0 * alpha);
    out.bresse_diameter = out.I_a_P.norm() / std::abs(alpha);
  }
  const double scale = 1.0 + P.norm() + out.inflection_diameter;
  for (const int p : points) {
    PathCurvature c;
    c.point = p;
    const Eigen::Vector3d A = planar(pointState(model, data, p).I_r_OP);
    const Eigen::Vector3d d = A - P;
    const double dA = d.norm();
    if (dA <= 1e-12 * scale) {
      c.at_pole = true;
      out.points.push_back(c);
      continue;
    }
    const Eigen::Vector3d u = d / dA;
    // W = P + dW u on the inflection circle; Euler-Savary dA^2 = (dA - dW)(dA - dC).
    const double dW = 2.0 * (out.inflection_centre - P).dot(u);
    if (std::abs(dA - dW) <= 1e-12 * scale) {
      c.straight = true;
    } else {
      const double dC = dA - dA * dA / (dA - dW);
      c.I_r_OC = P + dC * u;
      c.radius = std::abs(dA - dC);
    }
    out.points.push_back(c);
  }
  return out;
}

}  // namespace kinviz
