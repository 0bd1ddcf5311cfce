#include "kinematics/algorithm/icr.hpp"

#include <cmath>

namespace kinviz {

Icr planarIcr(const Eigen::Vector3d& I_r_OP, const Eigen::Vector3d& I_v_P,
              const Eigen::Vector3d& I_omega) {
  Icr icr;
  const double w2 = I_omega.squaredNorm();
  const double w = std::sqrt(w2), v = I_v_P.norm();
  if (w == 0.0 && v == 0.0) {
    icr.at_rest = true;
    return icr;
  }
  if (w * (I_r_OP.norm() + 1.0) <= kIcrRelativeTolerance * v) {
    icr.at_infinity = true;
    const Eigen::Vector3d perp(-I_v_P.y(), I_v_P.x(), 0.0);
    const double n = perp.norm();
    icr.direction = n > 0.0 ? Eigen::Vector3d(perp / n) : Eigen::Vector3d::Zero();
    return icr;
  }
  icr.I_r_OC = I_r_OP + I_omega.cross(I_v_P) / w2;
  return icr;
}

Icr planarIcr(const NodeState& s) {
  return planarIcr(s.I_r_ON, s.I_v_N, s.I_omega_IN);
}

Icr relativeIcr(const NodeState& i, const NodeState& j) {
  // Relative velocity field of j with respect to i, at j's origin P.
  const Eigen::Vector3d P = j.I_r_ON;
  const Eigen::Vector3d v_i_at_P = i.I_v_N + i.I_omega_IN.cross(P - i.I_r_ON);
  return planarIcr(P, j.I_v_N - v_i_at_P, j.I_omega_IN - i.I_omega_IN);
}

ScrewAxis screwAxis(const NodeState& s) {
  ScrewAxis axis;
  const double w = s.I_omega_IN.norm(), v = s.I_v_N.norm();
  axis.angular_speed = w;
  axis.I_r_OA = s.I_r_ON;
  if (w == 0.0 && v == 0.0) {
    axis.at_rest = true;
    return axis;
  }
  if (w * (s.I_r_ON.norm() + 1.0) <= kIcrRelativeTolerance * v) {
    axis.pure_translation = true;
    axis.direction = s.I_v_N / v;
    return axis;
  }
  axis.direction = s.I_omega_IN / w;
  axis.pitch = s.I_omega_IN.dot(s.I_v_N) / (w * w);
  axis.I_r_OA = s.I_r_ON + s.I_omega_IN.cross(s.I_v_N) / (w * w);
  return axis;
}

Centrodes sampleCentrodes(const Model& model, Data& data, int frame, int relative_to,
                          const std::vector<double>& times) {
  Centrodes out;
  for (double t : times) {
    evaluate(model, data, t);
    const NodeState ref = frameState(model, data, relative_to);
    const NodeState body = frameState(model, data, frame);
    const Icr icr = relativeIcr(ref, body);
    if (icr.at_infinity || icr.at_rest) continue;
    out.times.push_back(t);
    out.fixed.push_back(ref.R_IN.transpose() * (icr.I_r_OC - ref.I_r_ON));
    out.moving.push_back(body.R_IN.transpose() * (icr.I_r_OC - body.I_r_ON));
  }
  return out;
}

}  // namespace kinviz
