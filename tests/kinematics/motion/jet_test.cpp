// The Jet library: its singular-safe sqrt, asin, acos, pow and atan2 against their closed-form
// limits, and the motion-expression compiler giving the very same numbers (one implementation).
#include "kinematics/motion/jet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "kinematics/motion/expression.hpp"

namespace kinviz {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Same number, including the sign of an infinity; NaN equals NaN.
bool same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

void expectSameJet(const Jet& a, const Jet& b, const std::string& what) {
  EXPECT_TRUE(same(a.v, b.v)) << what << ": value " << a.v << " vs " << b.v;
  EXPECT_TRUE(same(a.d, b.d)) << what << ": rate " << a.d << " vs " << b.d;
  EXPECT_TRUE(same(a.dd, b.dd)) << what << ": acceleration " << a.dd << " vs " << b.dd;
}

struct SingularCase {
  const char* expression;
  double t;
  std::function<Jet(Jet)> jet;  // the same function built from jet.hpp, of Jet::variable(t)
  Jet expected;
};

TEST(Jet, SingularPointsAgreeWithTheExpressionCompiler) {
  const double half_pi = std::asin(1.0), pi = std::acos(-1.0);
  const std::vector<SingularCase> cases = {
      // sqrt at 0: moving argument gives one-sided infinities, a kink (u' = 0) +inf, +inf.
      {"sqrt(t)", 0.0, [](Jet t) { return sqrt(t); }, {0.0, kInf, -kInf}},
      {"sqrt(t^2)", 0.0, [](Jet t) { return sqrt(t * t); }, {0.0, kInf, kInf}},
      {"sqrt(-t)", 0.0, [](Jet t) { return sqrt(-t); }, {0.0, -kInf, -kInf}},
      // asin and acos at +-1.
      {"asin(t)", 1.0, [](Jet t) { return asin(t); }, {half_pi, kInf, kInf}},
      {"asin(t)", -1.0, [](Jet t) { return asin(t); }, {-half_pi, kInf, -kInf}},
      {"asin(-t)", 1.0, [](Jet t) { return asin(-t); }, {-half_pi, -kInf, -kInf}},
      {"acos(t)", 1.0, [](Jet t) { return acos(t); }, {0.0, -kInf, -kInf}},
      {"acos(t)", -1.0, [](Jet t) { return acos(t); }, {pi, -kInf, kInf}},
      {"acos(-t)", 1.0, [](Jet t) { return acos(-t); }, {pi, kInf, kInf}},
      // At a turning point of the argument (u' = 0) the derivatives are undetermined: +inf.
      {"asin(cos(t))", 0.0, [](Jet t) { return asin(cos(t)); }, {half_pi, kInf, kInf}},
      {"acos(cos(t))", 0.0, [](Jet t) { return acos(cos(t)); }, {0.0, kInf, kInf}},
      // Non-integer powers at 0: infinite below 1, the finite limits above.
      {"t^0.5", 0.0, [](Jet t) { return pow(t, 0.5); }, {0.0, kInf, -kInf}},
      {"(t^2)^1.5", 0.0, [](Jet t) { return pow(t * t, 1.5); }, {0.0, 0.0, 0.0}},
      // atan2 at the origin.
      {"atan2(t, t)", 0.0, [](Jet t) { return atan2(t, t); }, {0.0, kInf, kInf}},
  };
  for (const SingularCase& c : cases) {
    const std::string what = std::string(c.expression) + " at t = " + std::to_string(c.t);
    const Jet from_jet = c.jet(Jet::variable(c.t));
    const Jet from_expression = Expression::parse(c.expression).evaluate(c.t);
    expectSameJet(from_expression, from_jet, what + " (expression vs jet.hpp)");
    expectSameJet(from_jet, c.expected, what + " (jet.hpp vs the limit)");
  }
}

TEST(Jet, RegularPointsAgreeWithTheExpressionCompiler) {
  // Away from the singular points both give the closed-form derivatives, bit for bit.
  for (const double t : {-0.7, 0.2, 0.9}) {
    const Jet x = Jet::variable(t);
    expectSameJet(Expression::parse("sqrt(t + 1)").evaluate(t), sqrt(x + Jet::constant(1.0)),
                  "sqrt(t + 1)");
    expectSameJet(Expression::parse("asin(t)").evaluate(t), asin(x), "asin(t)");
    expectSameJet(Expression::parse("acos(t)").evaluate(t), acos(x), "acos(t)");
    const double s = std::sqrt(1.0 - t * t);
    EXPECT_DOUBLE_EQ(asin(x).d, 1.0 / s);
    EXPECT_DOUBLE_EQ(acos(x).dd, -t / (s * s * s));
  }
}

}  // namespace
}  // namespace kinviz
