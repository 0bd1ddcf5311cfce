#include "kinematics/dynamics_step.hpp"

#include "kinematics/aba.hpp"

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
  if (integrator == Integrator::SemiImplicitEuler) {
    s.qd += h * accelerations(model, data, law, t, s.q, s.qd);
    s.q += h * s.qd;
    return;
  }
  const Eigen::VectorXd k1q = s.qd;
  const Eigen::VectorXd k1v = accelerations(model, data, law, t, s.q, s.qd);
  const Eigen::VectorXd k2q = s.qd + 0.5 * h * k1v;
  const Eigen::VectorXd k2v =
      accelerations(model, data, law, t + 0.5 * h, s.q + 0.5 * h * k1q, k2q);
  const Eigen::VectorXd k3q = s.qd + 0.5 * h * k2v;
  const Eigen::VectorXd k3v =
      accelerations(model, data, law, t + 0.5 * h, s.q + 0.5 * h * k2q, k3q);
  const Eigen::VectorXd k4q = s.qd + h * k3v;
  const Eigen::VectorXd k4v = accelerations(model, data, law, t + h, s.q + h * k3q, k4q);
  s.q += (h / 6.0) * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
  s.qd += (h / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

}  // namespace kinviz
