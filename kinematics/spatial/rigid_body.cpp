#include "kinematics/spatial/rigid_body.hpp"

#include <Eigen/Geometry>

namespace kinviz {

Eigen::Vector3d pointVelocity(const Eigen::Vector3d& v_P, const Eigen::Vector3d& omega,
                              const Eigen::Vector3d& r_PQ) {
  return v_P + omega.cross(r_PQ);
}

Eigen::Vector3d pointAcceleration(const Eigen::Vector3d& a_P, const Eigen::Vector3d& omega,
                                  const Eigen::Vector3d& alpha, const Eigen::Vector3d& r_PQ) {
  return a_P + alpha.cross(r_PQ) + omega.cross(omega.cross(r_PQ));
}

Eigen::Vector3d movingFrameDerivative(const Eigen::Vector3d& B_r, const Eigen::Vector3d& Bdot_r,
                                      const Eigen::Vector3d& B_omega_IB) {
  return Bdot_r + B_omega_IB.cross(B_r);
}

Eigen::Vector3d movingPointVelocity(const Eigen::Vector3d& v_B, const Eigen::Vector3d& omega,
                                    const Eigen::Vector3d& r_BP, const Eigen::Vector3d& v_rel) {
  return v_B + omega.cross(r_BP) + v_rel;
}

Eigen::Vector3d movingPointAcceleration(const Eigen::Vector3d& a_B, const Eigen::Vector3d& omega,
                                        const Eigen::Vector3d& alpha, const Eigen::Vector3d& r_BP,
                                        const Eigen::Vector3d& v_rel,
                                        const Eigen::Vector3d& a_rel) {
  return a_B + alpha.cross(r_BP) + omega.cross(omega.cross(r_BP)) + 2.0 * omega.cross(v_rel) +
         a_rel;
}

}  // namespace kinviz
