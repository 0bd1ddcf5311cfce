#pragma once
// Fixed-step time integration of the equations of motion
//   M(q) qdd + h(q, qd) = tau(t, q, qd) - D qd      (D: the coordinates' viscous damping)
// with the accelerations from the articulated-body algorithm (aba.hpp).
//   RK4: the classical fourth-order Runge-Kutta step on (q, qd); global error O(h^4).
//   Semi-implicit (symplectic) Euler: qd' = qd + h qdd(q, qd), q' = q + h qd'; first order, but
//   its energy error stays bounded (O(h)) instead of drifting.

#include <Eigen/Core>
#include <functional>

#include "kinematics/dynamics_data.hpp"
#include "kinematics/model.hpp"

namespace kinviz {

/// Generalized coordinates and their rates, indexed like model.coordinates.
struct MechanicalState {
  Eigen::VectorXd q;
  Eigen::VectorXd qd;
};

/// tau(t, q, qd): the applied joint forces, written into `tau` (sized like q).
using JointForceLaw = std::function<void(double t, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd, Eigen::VectorXd& tau)>;

/// qdd at (t, q, qd): aba with tau(t, q, qd) - D qd; an empty law applies no force.
Eigen::VectorXd accelerations(const Model& model, DynamicsData& data, const JointForceLaw& law,
                              double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

/// Advances `state` from time t to t + h with the chosen integrator.
void stepDynamics(const Model& model, DynamicsData& data, Integrator integrator,
                  const JointForceLaw& law, double t, double h, MechanicalState& state);

}  // namespace kinviz
