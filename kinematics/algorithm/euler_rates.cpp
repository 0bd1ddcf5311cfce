#include "kinematics/algorithm/euler_rates.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz {

std::vector<EulerJoint> eulerJoints(const Model& model) {
  std::vector<EulerJoint> out;
  for (std::size_t f = 1; f < model.frames.size(); ++f) {
    const Frame& fr = model.frames[f];
    if (fr.joint_type != JointType::Spherical && fr.joint_type != JointType::Free) continue;
    EulerJoint j;
    j.frame = int(f);
    int node = fr.node;
    bool ok = true;
    for (int k = 2; k >= 0 && ok; --k) {
      ok = node >= 0 && model.nodes[std::size_t(node)].joint == AxisJoint::Revolute &&
           model.nodes[std::size_t(node)].coordinate >= 0;
      if (!ok) break;
      j.nodes[std::size_t(k)] = node;
      j.coordinates[std::size_t(k)] = model.nodes[std::size_t(node)].coordinate;
      node = model.nodes[std::size_t(node)].parent;
    }
    if (ok) out.push_back(j);
  }
  return out;
}

JointEulerRates jointEulerRates(const Model& model, const Data& data, const EulerJoint& joint) {
  JointEulerRates out;
  for (int k = 0; k < 3; ++k) {
    const Node& node = model.nodes[std::size_t(joint.nodes[std::size_t(k)])];
    // The node turns about its axis after its placement on the parent, which the angles
    // before it have turned.
    const Eigen::Matrix3d R_parent =
        node.parent >= 0 ? data.nodes[std::size_t(node.parent)].R_IN : Eigen::Matrix3d::Identity();
    out.E_I.col(k) = R_parent * node.R_placement * node.axis;
    out.qd(k) = data.q[std::size_t(joint.coordinates[std::size_t(k)])].d;
  }
  const Eigen::Matrix3d R_IB = frameState(model, data, joint.frame).R_IN;
  out.E_B = R_IB.transpose() * out.E_I;
  out.det = out.E_I.determinant();
  out.invertible = std::abs(out.det) > kEulerRateInverseTolerance;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  out.E_I_inverse =
      out.invertible ? Eigen::Matrix3d(out.E_I.inverse()) : Eigen::Matrix3d::Constant(kNaN);
  out.E_B_inverse =
      out.invertible ? Eigen::Matrix3d(out.E_B.inverse()) : Eigen::Matrix3d::Constant(kNaN);
  out.I_omega_rel = out.E_I * out.qd;
  out.B_omega_rel = out.E_B * out.qd;
  return out;
}

}  // namespace kinviz
