#include "kinematics/algorithm/planar_motion.hpp"

#include <cmath>

namespace kinviz {

bool movesInThePlane(const NodeState& s) {
  const auto offPlane = [](const Eigen::Vector3d& v, bool along_z) {
    const double off = along_z ? std::hypot(v.x(), v.y()) : std::abs(v.z());
    return !(off <= kPlanarMotionTolerance * (1.0 + v.norm()));
  };
  const Eigen::Vector3d z = s.R_IN.col(2);
  return !(offPlane(s.I_omega_IN, true) || offPlane(s.I_alpha_IN, true) ||
           offPlane(s.I_v_N, false) || offPlane(s.I_a_N, false) ||
           !(std::hypot(z.x(), z.y()) <= kPlanarMotionTolerance));
}

}  // namespace kinviz
