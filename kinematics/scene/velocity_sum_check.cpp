#include "kinematics/scene/velocity_sum_check.hpp"

#include <algorithm>
#include <cmath>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz {

namespace {

constexpr int kSamples = 7;
constexpr double kRelativeTolerance = 1e-7;

}  // namespace

void checkVelocitySums(const Scene& scene, const std::vector<ShowDescription::VelocitySum>& written,
                       const std::string& source) {
  const std::vector<VelocitySum>& sums = scene.show.velocity_sums;
  if (sums.empty() || written.size() != sums.size()) return;
  const Model& m = scene.model;
  Data data(m);
  // Instants spread over the span, away from its ends and from symmetric points of a motion.
  std::vector<double> times;
  const double span = m.end_time - m.start_time;
  for (int k = 0; k < kSamples; ++k)
    times.push_back(m.start_time + span * (double(k) + 0.37) / double(kSamples));
  // The largest relative velocity of each point on each entry's frame, over the instants.
  std::vector<double> worst_base(sums.size(), 0.0), worst_point(sums.size(), 0.0);
  for (const double t : times) {
    evaluate(m, data, t);
    for (std::size_t i = 0; i < sums.size(); ++i) {
      const NodeState f = frameState(m, data, sums[i].frame);
      const auto relative = [&](int p) {
        const PointState s = pointState(m, data, p);
        const Eigen::Vector3d r = s.I_r_OP - f.I_r_ON;
        const Eigen::Vector3d rel = s.I_v_P - f.I_v_N - f.I_omega_IN.cross(r);
        const double size = 1.0 + s.I_v_P.norm() + f.I_v_N.norm() + f.I_omega_IN.norm() * r.norm();
        return rel.norm() / size;
      };
      worst_base[i] = std::max(worst_base[i], relative(sums[i].base));
      worst_point[i] = std::max(worst_point[i], relative(sums[i].point));
    }
  }
  for (std::size_t i = 0; i < sums.size(); ++i) {
    const bool base_moves = !(worst_base[i] <= kRelativeTolerance);
    const bool point_moves = !(worst_point[i] <= kRelativeTolerance);
    if (!base_moves && !point_moves) continue;
    const ShowDescription::VelocitySum& w = written[i];
    const SourceText& culprit = base_moves ? w.base : w.point;
    const std::string P = w.base.text, Q = w.point.text, F = w.frame.text;
    throw SceneError(source, culprit.at.line, culprit.at.column + (culprit.quoted ? 1 : 0),
                     "show velocity_sum: " + culprit.text + " is not fixed on frame " + F +
                         " (it moves relative to " + F + "), so v_" + Q + " = v_" + P +
                         " + omega_" + F + " x r_" + P + Q +
                         " does not hold; expected a point and a base point both fixed on " + F);
  }
}

}  // namespace kinviz
