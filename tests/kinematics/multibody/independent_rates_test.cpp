// The coordinates' rates as a map of the independent ones: S qdot_i reproduces every rate the
// evaluation computes (loops, links to coordinates and to mobile bases included).
#include "kinematics/multibody/independent_rates.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

Scene load(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

TEST(IndependentRates, SolvedAndLinkedCoordinatesAreNotIndependent) {
  const Scene s = load("four_bar");
  const Model& m = s.model;
  EXPECT_TRUE(isIndependentCoordinate(m, m.coordinateIndex("theta2")));
  EXPECT_FALSE(isIndependentCoordinate(m, m.coordinateIndex("theta3")));
  EXPECT_FALSE(isIndependentCoordinate(m, m.coordinateIndex("theta4")));
  Data d(m);
  evaluate(m, d, 0.6);
  const IndependentRates r = independentRates(m, d);
  ASSERT_EQ(r.independent, std::vector<int>{m.coordinateIndex("theta2")});
  EXPECT_EQ(r.S.rows(), 3);
  EXPECT_EQ(r.S.cols(), 1);
}

TEST(IndependentRates, MapTheIndependentRatesToEveryRate) {
  for (const char* name : {"four_bar", "slider_crank", "rolling_wheel", "diff_drive", "bicycle",
                           "two_link", "spatial_arm", "quadrotor", "legged_walker"}) {
    SCOPED_TRACE(name);
    const Scene s = load(name);
    const Model& m = s.model;
    Data d(m);
    for (const double t : {0.0, 0.37, 1.3, 2.9}) {
      SCOPED_TRACE(t);
      evaluate(m, d, t);
      const IndependentRates r = independentRates(m, d);
      Eigen::VectorXd qd_i(Eigen::Index(r.independent.size()));
      for (std::size_t k = 0; k < r.independent.size(); ++k)
        qd_i(Eigen::Index(k)) = d.q[std::size_t(r.independent[k])].d;
      const Eigen::VectorXd qd = r.S * qd_i;
      for (std::size_t c = 0; c < m.coordinates.size(); ++c)
        EXPECT_NEAR(qd(Eigen::Index(c)), d.q[c].d, 1e-12 * (1.0 + std::abs(d.q[c].d)))
            << m.coordinates[c].name;
    }
  }
}

}  // namespace
}  // namespace kinviz
