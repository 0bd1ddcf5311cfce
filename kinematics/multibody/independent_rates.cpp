#include "kinematics/multibody/independent_rates.hpp"

#include <Eigen/QR>

#include "kinematics/multibody/constraint_jacobian.hpp"

namespace kinviz {

bool isIndependentCoordinate(const Model& model, int c) {
  const Coordinate& k = model.coordinates[std::size_t(c)];
  if (k.kind == MotionKind::Solved) return false;
  return !(k.kind == MotionKind::Linked && k.link.coordinate >= 0);
}

IndependentRates independentRates(const Model& model, const Data& data) {
  const Eigen::Index n = Eigen::Index(model.coordinates.size());
  IndependentRates out;
  for (Eigen::Index c = 0; c < n; ++c)
    if (isIndependentCoordinate(model, int(c))) out.independent.push_back(int(c));
  out.S = Eigen::MatrixXd::Zero(n, Eigen::Index(out.independent.size()));
  std::vector<bool> known(std::size_t(n), false);
  for (std::size_t k = 0; k < out.independent.size(); ++k) {
    out.S(out.independent[k], Eigen::Index(k)) = 1.0;
    known[std::size_t(out.independent[k])] = true;
  }
  // Linked rows whose source is known; repeated for chains of links.
  const auto resolveLinks = [&] {
    for (bool changed = true; changed;) {
      changed = false;
      for (Eigen::Index c = 0; c < n; ++c) {
        const Coordinate& k = model.coordinates[std::size_t(c)];
        if (known[std::size_t(c)] || k.kind != MotionKind::Linked) continue;
        if (!known[std::size_t(k.link.coordinate)]) continue;
        out.S.row(c) = k.link.scale * out.S.row(k.link.coordinate);
        known[std::size_t(c)] = changed = true;
      }
    }
  };
  resolveLinks();
  std::vector<int> solved, other;
  for (Eigen::Index c = 0; c < n; ++c)
    (model.coordinates[std::size_t(c)].kind == MotionKind::Solved ? solved : other)
        .push_back(int(c));
  if (!solved.empty() && model.loopEquationCount() > 0) {
    const Eigen::MatrixXd Jc = constraintJacobian(model, data);
    Eigen::MatrixXd Js(Jc.rows(), Eigen::Index(solved.size()));
    for (std::size_t k = 0; k < solved.size(); ++k) Js.col(Eigen::Index(k)) = Jc.col(solved[k]);
    // Rates of the other coordinates; a link to a Solved coordinate is still unknown (zero) here.
    Eigen::MatrixXd JoSo = Eigen::MatrixXd::Zero(Jc.rows(), out.S.cols());
    for (const int c : other) JoSo += Jc.col(c) * out.S.row(c);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Js);
    const Eigen::MatrixXd Ss = qr.solve(-JoSo);
    for (std::size_t k = 0; k < solved.size(); ++k) {
      out.S.row(solved[k]) = Ss.row(Eigen::Index(k));
      known[std::size_t(solved[k])] = true;
    }
  }
  resolveLinks();
  return out;
}

}  // namespace kinviz
