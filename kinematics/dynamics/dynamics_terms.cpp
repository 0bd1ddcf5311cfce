#include "kinematics/dynamics/dynamics_terms.hpp"

#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/rnea.hpp"

namespace kinviz {

DynamicsTerms dynamicsTerms(const Model& m, const Data& data, DynamicsData& dd) {
  const auto n = Eigen::Index(m.coordinates.size());
  Eigen::VectorXd q(n), qd(n), damping(n);
  DynamicsTerms t;
  t.qdd.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    q(i) = data.q[std::size_t(i)].v;
    qd(i) = data.q[std::size_t(i)].d;
    t.qdd(i) = data.q[std::size_t(i)].dd;
    damping(i) = m.coordinates[std::size_t(i)].damping;
  }
  t.tau = rnea(m, dd, q, qd, t.qdd);
  t.D_qd = damping.cwiseProduct(qd);
  t.tau += t.D_qd;
  t.G = gravityForces(m, dd, q);
  t.C_qd = biasForces(m, dd, q, qd) - t.G;
  t.M = crba(m, dd, q);
  t.M_qdd = t.M * t.qdd;
  return t;
}

}  // namespace kinviz
