#include "kinematics/dynamics_step.hpp"

#include "kinematics/aba.hpp"
#include "kinematics/fixed_step.hpp"

namespace kinviz {

Eigen::VectorXd accelerations(const Model& model, DynamicsData& data, const JointForceLaw& law,
                              double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(q.size());
  if (law) law(t, q, qd, tau);
  for (std::size_t i = 0; i < model.coordinates.size(); ++i)
    tau(Eigen::Index(i)) -= model.coordinates[i].damping * qd(Eigen::Index(i));
  return aba(model, data, q, qd, tau);
}

void stepDynamics(const Model& model, DynamicsData& data, Integrator integrator,
                  const JointForceLaw& law, double t, double h, MechanicalState& s) {
  const auto a = [&](double time, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    return accelerations(model, data, law, time, q, qd);
  };
  if (integrator == Integrator::SemiImplicitEuler)
    semiImplicitEulerStep(a, t, s.q, s.qd, h);
  else
    rk4StepSecondOrder(a, t, s.q, s.qd, h);
}

}  // namespace kinviz
