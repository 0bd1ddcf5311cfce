#pragma once
// What a mobile base's inputs do at one instant, for `kinviz eval`: the input Jacobian from the
// two inputs (DiffDrive: left and right wheel speeds in rad/s; Bicycle, Ackermann: the rear-axle
// speed in m/s and the steering angle in rad) to the body twist (v_x, v_y in the base's own
// frame, omega about z), and the nonholonomic constraint of rolling without slipping sideways:
//   A(q) qdot = -sin(theta) xdot + cos(theta) ydot = 0
// (the base's origin moves only along its heading: v_y = 0 whatever the inputs). The Jacobian is
// exact, in closed form (Bicycle and Ackermann turn at omega = v tan(delta) / L alike),
// taken at the inputs' values at t (the map is linear for a differential drive only).

#include <Eigen/Core>
#include <array>
#include <string>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

struct BaseInputMap {
  std::array<std::string, 2> inputs;            ///< "left", "right" or "speed", "steering"
  std::array<std::string, 2> units;             ///< "rad/s" or "m/s", "rad"
  Eigen::Vector2d u = Eigen::Vector2d::Zero();  ///< the inputs at t
  /// d(v_x, v_y, omega)/d(inputs): rows v_x, v_y (m/s), omega (rad/s)
  Eigen::Matrix<double, 3, 2> J = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Vector3d twist = Eigen::Vector3d::Zero();       ///< (v_x, v_y, omega) from the inputs
  Eigen::Vector3d constraint = Eigen::Vector3d::Zero();  ///< A(q) = (-sin th, cos th, 0)
  double constraint_value = 0.0;  ///< A(q) (xdot, ydot, thetadot) of the evaluated state
};

/// The map of model.bases[base] at the evaluated state `data` (time data.time).
BaseInputMap baseInputMap(const Model& model, const Data& data, int base);

}  // namespace kinviz
