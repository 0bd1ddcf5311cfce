#include "kinematics/bases/base_input_map.hpp"

#include <cmath>

namespace kinviz {

BaseInputMap baseInputMap(const Model& model, const Data& data, int index) {
  const MobileBase& base = model.bases[std::size_t(index)];
  BaseInputMap out;
  out.u = {base.input_a.value(data.time), base.input_b.value(data.time)};
  const double r = base.wheel_radius;
  if (base.kind == MobileBase::Kind::DiffDrive) {
    out.inputs = {"left", "right"};
    out.units = {"rad/s", "rad/s"};
    // v = r (wL + wR) / 2, omega = r (wR - wL) / track.
    out.J << r / 2, r / 2, 0, 0, -r / base.track, r / base.track;
  } else {
    out.inputs = {"speed", "steering"};
    out.units = {"m/s", "rad"};
    // v = speed, omega = speed tan(delta) / L.
    const double L = base.wheelbase, d = out.u(1), c = std::cos(d);
    out.J << 1, 0, 0, 0, std::tan(d) / L, out.u(0) / (L * c * c);
  }
  if (base.kind == MobileBase::Kind::DiffDrive) {
    out.twist = out.J * out.u;
  } else {
    out.twist = {out.u(0), 0.0, out.u(0) * std::tan(out.u(1)) / base.wheelbase};
  }
  // The pose coordinates of this base: x, y, theta.
  Eigen::Vector3d pose = Eigen::Vector3d::Zero(), rates = Eigen::Vector3d::Zero();
  for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
    const Coordinate& k = model.coordinates[c];
    if (k.kind != MotionKind::Linked || k.link.base != index || k.link.signal > MobileBase::Theta)
      continue;
    pose(k.link.signal) = data.q[c].v;
    rates(k.link.signal) = data.q[c].d;
  }
  out.constraint = {-std::sin(pose(2)), std::cos(pose(2)), 0.0};
  out.constraint_value = out.constraint.dot(rates);
  return out;
}

}  // namespace kinviz
