// The "terms" object of `eval --terms` (and of plots asking for terms.*): present only when asked
// for, the points' terms summing to the points' totals and the dynamics terms to tau, E(q) qd
// equal to the frame's angular velocity, and --relative-to's names.
#include "app/eval/eval_terms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/args.hpp"
#include "app/eval/quantities.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

Scene scene(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

struct Values {
  QuantitySet set;
  std::vector<double> v;
  double operator()(const std::string& path) const {
    const int c = set.columnIndex(path);
    EXPECT_GE(c, 0) << path;
    return c < 0 ? 0.0 : v[std::size_t(set.columns()[std::size_t(c)].slot)];
  }
};

TEST(EvalTerms, OnlyWhenAskedFor) {
  const Scene s = scene("two_link");
  QuantitySet plain(s);
  EXPECT_EQ(plain.columnIndex("terms.points.Q.velocity.total.x"), -1);
  TermsRequest on;
  on.on = true;
  QuantitySet terms(s, 0, false, {}, on);
  EXPECT_GE(terms.columnIndex("terms.points.Q.velocity.total.x"), 0);
  EXPECT_EQ(terms.columnIndex("terms.points.O.velocity.total.x"), -1);  // fixed to I
  // The rest of the tree is the same.
  for (const QuantityColumn& c : plain.columns()) EXPECT_GE(terms.columnIndex(c.path), 0);
}

TEST(EvalTerms, TwoLinkTermsSumToTheTotals) {
  const Scene s = scene("two_link");
  Values q{QuantitySet(s, 0, false, {}, termsRequest(s.model, "P")), {}};
  q.set.evaluate(0.7, q.v);
  for (const char* c : {"x", "y", "z"}) {
    const std::string v = "terms.points.Q.velocity.", a = "terms.points.Q.acceleration.";
    const std::string x = std::string(".") + c;
    EXPECT_NEAR(q(v + "base" + x) + q(v + "omega_x_r" + x) + q(v + "relative" + x),
                q("points.Q.velocity" + x), 1e-12);
    EXPECT_NEAR(q(a + "transport" + x) + q(a + "coriolis" + x) + q(a + "relative" + x),
                q("points.Q.acceleration" + x), 1e-12);
    EXPECT_NEAR(q(a + "base" + x) + q(a + "alpha_x_r" + x) + q(a + "centripetal" + x),
                q(a + "transport" + x), 1e-12);
    EXPECT_EQ(q(v + "base" + x), q("points.P.velocity" + x));
  }
  // Relative to the elbow P on link 1, Q turns about P at theta2': |v_rel| = a2 |theta2'|.
  const double vrx = q("terms.points.Q.velocity.relative.x"),
               vry = q("terms.points.Q.velocity.relative.y");
  EXPECT_NEAR(std::hypot(vrx, vry), 0.75 * std::abs(q("coordinates.theta2.qd")), 1e-12);
  for (const char* c : {"theta1", "theta2"}) {
    const std::string d = "terms.dynamics.";
    EXPECT_NEAR(q(d + "M_qdd." + c) + q(d + "C_qd." + c) + q(d + "G." + c) + q(d + "D_qd." + c),
                q(std::string("dynamics.tau.") + c), 1e-12);
    EXPECT_NEAR(q(d + "C_qd." + c) + q(d + "G." + c), q(std::string("dynamics.bias.") + c), 1e-12);
  }
  EXPECT_EQ(q("terms.dynamics.M.0.1"), q("dynamics.mass_matrix.0.1"));
}

TEST(EvalTerms, EulerRateMatrixTimesRatesIsOmega) {
  const Scene s = scene("euler_zxz");
  TermsRequest on;
  on.on = true;
  Values q{QuantitySet(s, 0, false, {}, on), {}};
  q.set.evaluate(1.6, q.v);
  const char* xyz[] = {"x", "y", "z"};
  const char* angles[] = {"psi", "theta", "phi"};
  for (int r = 0; r < 3; ++r) {
    double w = 0.0;
    for (int c = 0; c < 3; ++c)
      w += q("terms.euler_rates.B.E_I." + std::to_string(r) + "." + std::to_string(c)) *
           q(std::string("coordinates.") + angles[c] + ".qd");
    EXPECT_NEAR(w, q(std::string("frames.B.angular_velocity.") + xyz[r]), 1e-12);
  }
  EXPECT_EQ(q("terms.euler_rates.B.invertible"), 1.0);
  q.set.evaluate(0.5, q.v);  // theta = 0 until t = 1.1: gimbal lock
  EXPECT_EQ(q("terms.euler_rates.B.invertible"), 0.0);
  std::string json;
  q.set.appendJson(json, q.v, true);
  EXPECT_NE(json.find("\"E_I_inverse\": [[null, null, null]"), std::string::npos) << json;
}

TEST(EvalTerms, RelativeToNamesAPointOrAFrame) {
  const Scene s = scene("two_link");
  const TermsRequest p = termsRequest(s.model, "P");
  EXPECT_EQ(p.frame, s.model.frameIndex("F1"));
  EXPECT_EQ(p.point, s.model.pointIndex("P"));
  const TermsRequest f = termsRequest(s.model, "F2");
  EXPECT_EQ(f.frame, s.model.frameIndex("F2"));
  EXPECT_EQ(f.point, -1);
  try {
    termsRequest(s.model, "F3");
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
}

TEST(EvalTerms, TextShowsEveryTerm) {
  const Scene s = scene("two_link");
  Data data(s.model);
  evaluate(s.model, data, 0.7);
  std::ostringstream os;
  appendEvalTermsText(os, s.model, data, termsRequest(s.model, "P"), 0, TextStyle{});
  const std::string t = os.str();
  for (const char* want : {"+ 2 omega x v_rel", "+ omega x (omega x r_BQ)", "= a_Q", "M(q)", "C q'",
                           "G(q)", "base point B = P"})
    EXPECT_NE(t.find(want), std::string::npos) << want << "\n" << t;
  EXPECT_EQ(t.find("-0.000000"), std::string::npos) << t;
}

}  // namespace
}  // namespace kinviz
