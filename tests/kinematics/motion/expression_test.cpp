#include "kinematics/motion/expression.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace kinviz {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

void expectJetNear(const Jet& actual, double v, double d, double dd, double tol,
                   const std::string& what) {
  EXPECT_NEAR(actual.v, v, tol * std::max(1.0, std::fabs(v))) << what << " value";
  EXPECT_NEAR(actual.d, d, tol * std::max(1.0, std::fabs(d))) << what << " first derivative";
  EXPECT_NEAR(actual.dd, dd, tol * std::max(1.0, std::fabs(dd))) << what << " second derivative";
}

// The ExpressionError thrown by parsing text, or a failure if none is thrown.
ExpressionError parseError(const std::string& text, const ParameterMap& params = {}) {
  try {
    Expression::parse(text, params);
  } catch (const ExpressionError& e) {
    return e;
  }
  ADD_FAILURE() << "parsing '" << text << "' did not throw";
  return ExpressionError("no error", text, 0);
}

// ---------------------------------------------------------------------------------------------
// Closed-form values and hand-derived derivatives.

struct ClosedForm {
  std::string text;
  std::function<double(double)> f, f1, f2;
};

TEST(Expression, MatchesClosedFormValuesAndDerivatives) {
  const ParameterMap params{{"a1", 1.7}, {"w", 2.5}, {"omega", 0.8}, {"phi0", 0.3}};
  const double a1 = 1.7, w = 2.5;
  const std::vector<ClosedForm> cases = {
      {"0.8*t", [](double t) { return 0.8 * t; }, [](double) { return 0.8; },
       [](double) { return 0.0; }},
      {"pi/4 + 0.5*sin(2*t)", [](double t) { return kPi / 4 + 0.5 * std::sin(2 * t); },
       [](double t) { return std::cos(2 * t); }, [](double t) { return -2 * std::sin(2 * t); }},
      {"a1 * cos(w*t)^2", [=](double t) { return a1 * std::pow(std::cos(w * t), 2); },
       [=](double t) { return -a1 * w * std::sin(2 * w * t); },
       [=](double t) { return -2 * a1 * w * w * std::cos(2 * w * t); }},
      {"t^3 - 2*t", [](double t) { return t * t * t - 2 * t; },
       [](double t) { return 3 * t * t - 2; }, [](double t) { return 6 * t; }},
      {"exp(-t)*sin(3*t)", [](double t) { return std::exp(-t) * std::sin(3 * t); },
       [](double t) { return std::exp(-t) * (3 * std::cos(3 * t) - std::sin(3 * t)); },
       [](double t) { return std::exp(-t) * (-8 * std::sin(3 * t) - 6 * std::cos(3 * t)); }},
      {"1/(1+t^2)", [](double t) { return 1 / (1 + t * t); },
       [](double t) { return -2 * t / std::pow(1 + t * t, 2); },
       [](double t) { return (6 * t * t - 2) / std::pow(1 + t * t, 3); }},
      {"log(2 + cos(t))", [](double t) { return std::log(2 + std::cos(t)); },
       [](double t) { return -std::sin(t) / (2 + std::cos(t)); },
       [](double t) { return -(2 * std::cos(t) + 1) / std::pow(2 + std::cos(t), 2); }},
      {"sqrt(1 + t*t)", [](double t) { return std::sqrt(1 + t * t); },
       [](double t) { return t / std::sqrt(1 + t * t); },
       [](double t) { return 1 / std::pow(1 + t * t, 1.5); }},
      {"atan2(sin(t), cos(t) + 2)",
       [](double t) { return std::atan2(std::sin(t), std::cos(t) + 2); },
       [](double t) { return (1 + 2 * std::cos(t)) / (5 + 4 * std::cos(t)); },
       [](double t) { return -6 * std::sin(t) / std::pow(5 + 4 * std::cos(t), 2); }},
      {"t^t", [](double t) { return std::pow(t, t); },
       [](double t) { return std::pow(t, t) * (std::log(t) + 1); },
       [](double t) { return std::pow(t, t) * (std::pow(std::log(t) + 1, 2) + 1 / t); }},
      {"2^t", [](double t) { return std::pow(2, t); },
       [](double t) { return std::log(2.0) * std::pow(2, t); },
       [](double t) { return std::pow(std::log(2.0), 2) * std::pow(2, t); }},
      {"omega*t + phi0 - e^0", [](double t) { return 0.8 * t + 0.3 - 1; },
       [](double) { return 0.8; }, [](double) { return 0.0; }},
      {"sinh(t) * cosh(t) - tanh(t)",
       [](double t) { return std::sinh(t) * std::cosh(t) - std::tanh(t); },
       [](double t) { return std::cosh(2 * t) - 1 / std::pow(std::cosh(t), 2); },
       [](double t) {
         return 2 * std::sinh(2 * t) + 2 * std::tanh(t) / std::pow(std::cosh(t), 2);
       }},
      {"tan(t/3)", [](double t) { return std::tan(t / 3); },
       [](double t) { return 1 / (3 * std::pow(std::cos(t / 3), 2)); },
       [](double t) { return 2 * std::tan(t / 3) / (9 * std::pow(std::cos(t / 3), 2)); }},
      {"asin(t/4) + acos(t/5) + atan(t)",
       [](double t) { return std::asin(t / 4) + std::acos(t / 5) + std::atan(t); },
       [](double t) {
         return 1 / std::sqrt(16 - t * t) - 1 / std::sqrt(25 - t * t) + 1 / (1 + t * t);
       },
       [](double t) {
         return t / std::pow(16 - t * t, 1.5) - t / std::pow(25 - t * t, 1.5) -
                2 * t / std::pow(1 + t * t, 2);
       }},
      {"pow(t, 1.5) + abs(t - 3) + min(t, 2) + max(t, 2)",
       [](double t) {
         return std::pow(t, 1.5) + std::fabs(t - 3) + std::min(t, 2.0) + std::max(t, 2.0);
       },
       [](double t) { return 1.5 * std::sqrt(t) + (t < 3 ? -1 : 1) + 1; },
       [](double t) { return 0.75 / std::sqrt(t); }},
      {"sign(t - 1) * t^2", [](double t) { return (t > 1 ? 1 : -1) * t * t; },
       [](double t) { return (t > 1 ? 1 : -1) * 2 * t; },
       [](double t) { return (t > 1 ? 1 : -1) * 2.0; }},
      {"t^-2", [](double t) { return 1 / (t * t); }, [](double t) { return -2 / (t * t * t); },
       [](double t) { return 6 / (t * t * t * t); }},
  };
  // Sample times inside every domain above (t > 0, |t| < 4, t != 1, 2, 3).
  for (const ClosedForm& c : cases) {
    const Expression e = Expression::parse(c.text, params);
    for (double t : {0.15, 0.7, 1.3, 2.6, 3.4}) {
      expectJetNear(e.evaluate(t), c.f(t), c.f1(t), c.f2(t), 1e-12,
                    c.text + " at t = " + std::to_string(t));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Every function's derivatives against central finite differences (tests only).

TEST(Expression, DerivativesOfEveryFunctionMatchFiniteDifferences) {
  const std::vector<std::string> texts = {
      "sin(1.3*t + 0.2)",
      "cos(t^2)",
      "tan(0.4*t)",
      "asin(0.3*t)",
      "acos(0.2*t + 0.1)",
      "atan(2*t - 1)",
      "atan2(t, 2 - t)",
      "atan2(cos(t), t + 3)",
      "sinh(0.7*t)",
      "cosh(t - 1)",
      "tanh(1.5*t)",
      "sqrt(t^2 + 0.5)",
      "exp(sin(t))",
      "log(t^2 + 1)",
      "abs(t - 0.35)",
      "min(t^2, 2 - t)",
      "max(t^2, 2 - t)",
      "pow(t + 2, t)",
      "(t + 2)^1.5",
      "(t - 3)^3",
      "(t + 4)^-3",
      "3^(t/2)",
      "t / (t^2 + 3)",
      "sign(t + 5)*t^4",
      "2 - t",
      "1/(t + 3)",
      "(t+3)^0.5 * (t+3)^-0.5",
  };
  const double h = 1e-5;
  for (const std::string& text : texts) {
    const Expression e = Expression::parse(text);
    for (double t : {-1.1, -0.4, 0.2, 0.9, 1.6}) {
      const Jet j = e.evaluate(t);
      const Jet jp = e.evaluate(t + h);
      const Jet jm = e.evaluate(t - h);
      const double fd1 = (jp.v - jm.v) / (2 * h);
      const double fd2 = (jp.d - jm.d) / (2 * h);
      const double fd2v = (jp.v - 2 * j.v + jm.v) / (h * h);
      EXPECT_NEAR(j.d, fd1, 1e-7 * std::max(1.0, std::fabs(j.d))) << text << " at t = " << t;
      EXPECT_NEAR(j.dd, fd2, 1e-7 * std::max(1.0, std::fabs(j.dd))) << text << " at t = " << t;
      EXPECT_NEAR(j.dd, fd2v, 1e-3 * std::max(1.0, std::fabs(j.dd))) << text << " at t = " << t;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Precedence and associativity.

TEST(Expression, PrecedenceAndAssociativity) {
  const std::vector<std::pair<std::string, double>> cases = {
      {"-2^2", -4.0},
      {"2^3^2", 512.0},
      {"(2^3)^2", 64.0},
      {"2*3+4", 10.0},
      {"2+3*4", 14.0},
      {"10-4-3", 3.0},
      {"8/4/2", 1.0},
      {"2^-1", 0.5},
      {"-2^-2", -0.25},
      {"(-2)^3", -8.0},
      {"(-2)^2", 4.0},
      {"2*-3", -6.0},
      {"+-+3", -3.0},
      {"1 - -1", 2.0},
      {"2^3*2", 16.0},
      {"2*3^2", 18.0},
      {"-3*-3", 9.0},
      {"12/3*2", 8.0},
      {"1+2-3+4", 4.0},
      {"2^2^-1", std::sqrt(2.0)},
      {".5 + 5. + 1e-3 + 2E2 + 1.5e+1", 220.501},
      {"((((1))))", 1.0},
      {"-(1+2)*3", -9.0},
      {" \t2 *\n 3 ", 6.0},
  };
  for (const auto& [text, expected] : cases) {
    const Expression e = Expression::parse(text);
    EXPECT_NEAR(e.value(0.0), expected, 1e-14) << text;
    EXPECT_FALSE(e.dependsOnTime()) << text;
  }
  // Unary minus binds looser than ^ with the variable too.
  expectJetNear(Expression::parse("-t^2").evaluate(3.0), -9.0, -6.0, -2.0, 1e-15, "-t^2");
  // Integer powers of negative bases: t^2 and t^3 at t < 0.
  expectJetNear(Expression::parse("t^2").evaluate(-3.0), 9.0, -6.0, 2.0, 1e-15, "t^2");
  expectJetNear(Expression::parse("t^3").evaluate(-2.0), -8.0, 12.0, -12.0, 1e-15, "t^3");
  expectJetNear(Expression::parse("t^-1").evaluate(-2.0), -0.5, -0.25, -0.25, 1e-15, "t^-1");
  expectJetNear(Expression::parse("t^0").evaluate(-2.0), 1.0, 0.0, 0.0, 0.0, "t^0");
  expectJetNear(Expression::parse("t^1").evaluate(-2.0), -2.0, 1.0, 0.0, 0.0, "t^1");
  expectJetNear(Expression::parse("t^2").evaluate(0.0), 0.0, 0.0, 2.0, 0.0, "t^2 at 0");
}

// ---------------------------------------------------------------------------------------------
// Errors: message kind and 1-based column.

struct ErrorCase {
  std::string text;
  int column;
  std::string message;  // expected substring of detail()
};

TEST(Expression, ParseErrorsCarryColumnAndClearMessage) {
  const ParameterMap params{{"omega", 2.0}, {"length", 0.5}};
  const std::vector<ErrorCase> cases = {
      {"2*omgea*t", 3, "unknown name 'omgea' (did you mean 'omega'?)"},
      {"lenght", 1, "did you mean 'length'?"},
      {"2*T", 3, "did you mean 't'?"},
      {"xyzzy + 1", 1, "unknown name 'xyzzy', expected t, pi, e, a scene parameter"},
      {"sin(2*(t+1)", 12,
       "unexpected end of expression, expected ',' or ')' to close '(' at "
       "column 4"},
      {"(1 + 2", 7, "expected ')' to close '(' at column 1"},
      {"(1 + 2 3)", 8, "expected ')' to close '(' at column 1, found '3'"},
      {"sin(t, 2)", 1, "function 'sin' takes 1 argument, got 2"},
      {"atan2(t)", 1, "function 'atan2' takes 2 arguments, got 1"},
      {"cos()", 1, "function 'cos' takes 1 argument, got 0"},
      {"1 +", 4, "unexpected end of expression, expected a number, name or '('"},
      {"", 1, "empty expression"},
      {"   ", 4, "empty expression"},
      {"2 * $", 5, "unexpected character '$'"},
      {"2*\xcf\x89*t", 3, "unexpected character '\xcf\x89'"},
      {"sinn(t)", 1, "unknown function 'sinn' (did you mean 'sin'?)"},
      {"foo(t)", 1, "unknown function 'foo'"},
      {"omega(t)", 1, "'omega' is not a function"},
      {"sin + 1", 1, "function 'sin' needs an argument list"},
      {"2t", 2, "unexpected 't' after a complete expression, expected an operator (missing '*'?)"},
      {"t)", 2, "unexpected ')' without a matching '('"},
      {"1, 2", 2, "unexpected ','"},
      {"2 * * 3", 5, "unexpected '*', expected a number, name or '('"},
      {"2**3", 3, "write powers with '^'"},
      {"()", 2, "unexpected ')', expected a number, name or '('"},
      {"1e+", 1, "malformed number '1e+', expected digits after the exponent"},
      {"3 + .", 5, "malformed number '.'"},
      {"1e999", 1, "out of the range"},
      {"log(-1)", 1, "log of -1 is undefined"},
      {"1/(2-2)", 2, "division by zero"},
      {"sqrt(-4)", 1, "sqrt of -4 is undefined"},
      {"asin(2)", 1, "asin of 2 is undefined (expects an argument in [-1, 1])"},
      {"(-8)^(1/3)", 5, "negative base -8"},
  };
  for (const ErrorCase& c : cases) {
    const ExpressionError e = parseError(c.text, params);
    EXPECT_EQ(e.column(), c.column) << c.text << ": " << e.what();
    EXPECT_NE(e.detail().find(c.message), std::string::npos)
        << c.text << ": got '" << e.detail() << "', expected it to contain '" << c.message << "'";
    EXPECT_EQ(e.text(), c.text);
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("column " + std::to_string(c.column) + ": ", 0), 0u) << what;
  }
}

TEST(Expression, RejectsRunawayNesting) {
  std::string deep(300, '(');
  deep += "t" + std::string(300, ')');
  EXPECT_NE(parseError(deep).detail().find("nests too deeply"), std::string::npos);
  // Right-nested products need one stack slot per level.
  std::string wide;
  for (int i = 0; i < 80; ++i) wide += "t*(";
  wide += "t" + std::string(80, ')');
  EXPECT_NE(parseError(wide).detail().find("too complex"), std::string::npos);
  // 60 levels are fine.
  std::string ok;
  for (int i = 0; i < 60; ++i) ok += "t*(";
  ok += "1" + std::string(60, ')');
  EXPECT_NEAR(Expression::parse(ok).value(1.01), std::pow(1.01, 60), 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Parameters.

TEST(Expression, ParametersFromMapAndLookup) {
  const ParameterMap params{{"w", 3.0}, {"amp", 0.25}, {"unused", 9.0}};
  const Expression e = Expression::parse("amp*sin(w*t) + amp", params);
  EXPECT_EQ(e.parameterNames(), (std::vector<std::string>{"amp", "w"}));
  expectJetNear(e.evaluate(0.4), 0.25 * std::sin(1.2) + 0.25, 0.75 * std::cos(1.2),
                -2.25 * std::sin(1.2), 1e-14, "amp*sin(w*t)+amp");

  int calls = 0;
  const ParameterLookup lookup = [&calls](std::string_view name) -> std::optional<double> {
    ++calls;
    if (name == "L") return 2.0;
    return std::nullopt;
  };
  const Expression g = Expression::parseWith("L*t", lookup, {"L"});
  EXPECT_GT(calls, 0);
  EXPECT_EQ(g.parameterNames(), std::vector<std::string>{"L"});
  EXPECT_DOUBLE_EQ(g.value(3.0), 6.0);
  try {
    Expression::parseWith("2*Mx", lookup, {"L", "M2"});
    FAIL() << "expected an ExpressionError";
  } catch (const ExpressionError& err) {
    EXPECT_EQ(err.column(), 3);
    EXPECT_NE(err.detail().find("did you mean 'M2'?"), std::string::npos) << err.detail();
  }
}

TEST(Expression, ReservedNamesAndBadParameters) {
  const ExpressionError e1 = parseError("e*t", {{"e", 0.3}});
  EXPECT_EQ(e1.column(), 1);
  EXPECT_NE(e1.detail().find("'e' is reserved"), std::string::npos) << e1.detail();
  // Not used: no conflict.
  EXPECT_NO_THROW(Expression::parse("2*t", {{"e", 0.3}}));
  const ExpressionError e2 = parseError("1 + k", {{"k", std::nan("")}});
  EXPECT_EQ(e2.column(), 5);
  EXPECT_NE(e2.detail().find("parameter 'k' is not a finite number"), std::string::npos);
  EXPECT_NEAR(Expression::parse("pi + e").value(0.0), kPi + std::numbers::e, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Constant folding, value semantics, metadata.

TEST(Expression, ConstantFoldingKeepsResults) {
  // Folded programs are short ...
  EXPECT_EQ(Expression::parse("pi/4 + 0.5*sin(2*t)").instructionCount(), 5u);
  EXPECT_EQ(Expression::parse("sin(pi/6)*2^3 + log(e)").instructionCount(), 1u);
  EXPECT_EQ(Expression::parse("k*(1+2)*t", {{"k", 2.0}}).instructionCount(), 2u);
  // ... and compute exactly what the same operations on Jets compute without folding.
  const Expression e = Expression::parse("pi/4 + 0.5*sin(2*t) - 3/t + (2 - t)/4");
  const Expression f = Expression::parse("3*2^2*t*t^2 - k/(1+t^2)", {{"k", 1.5}});
  for (double t = -2.0; t <= 2.0; t += 0.37) {
    const Jet T = Jet::variable(t);
    const Jet ref_e = Jet::constant(kPi) / Jet::constant(4.0) +
                      Jet::constant(0.5) * sin(Jet::constant(2.0) * T) - Jet::constant(3.0) / T +
                      (Jet::constant(2.0) - T) / Jet::constant(4.0);
    expectJetNear(e.evaluate(t), ref_e.v, ref_e.d, ref_e.dd, 1e-15, "folded e");
    const Jet ref_f =
        Jet::constant(12.0) * T * T * T - Jet::constant(1.5) / (Jet::constant(1.0) + T * T);
    expectJetNear(f.evaluate(t), ref_f.v, ref_f.d, ref_f.dd, 1e-14, "folded f");
    // The same expression written with the constants pre-combined.
    expectJetNear(Expression::parse("12*t^3 - 1.5/(1+t^2)").evaluate(t), ref_f.v, ref_f.d, ref_f.dd,
                  1e-14, "pre-combined f");
  }
  const Expression c = Expression::parse("sin(pi/6)*2^3 + log(e)");
  EXPECT_FALSE(c.dependsOnTime());
  expectJetNear(c.evaluate(7.0), 5.0, 0.0, 0.0, 1e-15, "constant");
}

TEST(Expression, IsACopyableValueWithMetadata) {
  Expression a = Expression::parse("w*t^2", {{"w", 2.0}});
  const Expression b = a;  // copy
  a = Expression::parse("t + 1");
  EXPECT_EQ(b.text(), "w*t^2");
  EXPECT_EQ(a.text(), "t + 1");
  expectJetNear(b.evaluate(3.0), 18.0, 12.0, 4.0, 1e-15, "copy");
  expectJetNear(a.evaluate(3.0), 4.0, 1.0, 0.0, 1e-15, "reassigned");
  EXPECT_TRUE(b.dependsOnTime());
  EXPECT_TRUE(Expression::parse("t - t").dependsOnTime());
  EXPECT_FALSE(Expression::parse("2*pi").dependsOnTime());
  const Expression zero;
  EXPECT_EQ(zero.text(), "0");
  EXPECT_FALSE(zero.dependsOnTime());
  expectJetNear(zero.evaluate(1.0), 0.0, 0.0, 0.0, 0.0, "default");
  EXPECT_TRUE(zero.parameterNames().empty());
}

// ---------------------------------------------------------------------------------------------
// Non-differentiable points and domain errors.

TEST(Expression, NonDifferentiablePointsGiveDocumentedOneSidedDerivatives) {
  expectJetNear(Expression::parse("abs(t)").evaluate(0.0), 0.0, 1.0, 0.0, 0.0, "abs(t) at 0");
  expectJetNear(Expression::parse("abs(-t)").evaluate(0.0), 0.0, -1.0, 0.0, 0.0, "abs(-t) at 0");
  expectJetNear(Expression::parse("abs(t)").evaluate(-2.0), 2.0, -1.0, 0.0, 0.0, "abs(t) at -2");
  // min/max ties take the first argument.
  expectJetNear(Expression::parse("min(t, 2 - t)").evaluate(1.0), 1.0, 1.0, 0.0, 0.0, "min tie");
  expectJetNear(Expression::parse("min(2 - t, t)").evaluate(1.0), 1.0, -1.0, 0.0, 0.0, "min tie");
  expectJetNear(Expression::parse("max(t^2, t)").evaluate(1.0), 1.0, 2.0, 2.0, 0.0, "max tie");
  expectJetNear(Expression::parse("sign(t)").evaluate(0.0), 0.0, 0.0, 0.0, 0.0, "sign at 0");
  // Infinite derivatives are +-inf, never NaN.
  const Jet s = Expression::parse("sqrt(t)").evaluate(0.0);
  EXPECT_EQ(s.v, 0.0);
  EXPECT_EQ(s.d, kInf);
  EXPECT_EQ(s.dd, -kInf);
  const Jet s2 = Expression::parse("sqrt(t^2)").evaluate(0.0);  // kink: undetermined
  EXPECT_EQ(s2.v, 0.0);
  EXPECT_EQ(s2.d, kInf);
  EXPECT_EQ(s2.dd, kInf);
  const Jet s3 = Expression::parse("sqrt(-t)").evaluate(0.0);
  EXPECT_EQ(s3.d, -kInf);
  EXPECT_EQ(s3.dd, -kInf);
  expectJetNear(Expression::parse("(t^2)^1.5").evaluate(0.0), 0.0, 0.0, 0.0, 0.0, "|t|^3 at 0");
  expectJetNear(Expression::parse("(t^2)^1.5").evaluate(-0.5), 0.125, -0.75, 3.0, 1e-15,
                "|t|^3 at -0.5");
  const Jet p = Expression::parse("t^1.5").evaluate(0.0);
  EXPECT_EQ(p.v, 0.0);
  EXPECT_EQ(p.d, 0.0);
  EXPECT_EQ(p.dd, kInf);
  const Jet as = Expression::parse("asin(t)").evaluate(1.0);
  EXPECT_NEAR(as.v, kPi / 2, 1e-15);
  EXPECT_EQ(as.d, kInf);
  EXPECT_EQ(as.dd, kInf);
  const Jet ac = Expression::parse("acos(-t)").evaluate(1.0);
  EXPECT_NEAR(ac.v, kPi, 1e-15);
  EXPECT_FALSE(std::isnan(ac.d) || std::isnan(ac.dd));
  const Jet a2 = Expression::parse("atan2(t, t)").evaluate(0.0);
  EXPECT_EQ(a2.d, kInf);
  EXPECT_EQ(a2.dd, kInf);
}

TEST(Expression, DomainErrorsAreNaNOrThrowWhenChecked) {
  const Expression lg = Expression::parse("1 + log(t)");
  EXPECT_TRUE(std::isnan(lg.evaluate(-1.0).v));
  try {
    lg.evaluateChecked(-1.0);
    FAIL() << "expected an ExpressionError";
  } catch (const ExpressionError& e) {
    EXPECT_EQ(e.column(), 5);
    EXPECT_EQ(e.detail(), "at t = -1: log of -1 is undefined (expects a positive argument)");
    EXPECT_EQ(e.text(), "1 + log(t)");
  }
  expectJetNear(lg.evaluateChecked(1.0), 1.0, 1.0, -1.0, 1e-15, "checked ok");

  struct Case {
    std::string text;
    double t;
    int column;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"asin(2*t)", 1.0, 1, "asin of 2 is undefined"},
      {"2 / t", 0.0, 3, "division by zero"},
      {"2 / (t - 1)", 1.0, 3, "division by zero"},
      {"t / 0.5 + sqrt(t)", 0.0, 11, "sqrt is not differentiable at 0"},
      {"sqrt(t - 1)", 0.0, 1, "sqrt of -1 is undefined"},
      {"t^0.5", -4.0, 2, "negative base -4 with the non-integer exponent 0.5"},
      {"t^-1", 0.0, 2, "0 raised to a negative exponent"},
      {"t^t", -1.0, 2, "needs a positive base"},
      {"pow(t, t)", 0.0, 1, "needs a positive base"},
      {"exp(t)", 1000.0, 1, "exp gives a non-finite value"},
      {"atan2(t, 0*t)", 0.0, 1, "atan2(0, 0)"},
      {"min(t, log(t))", -1.0, 8, "log of -1"},
  };
  for (const Case& c : cases) {
    const Expression e = Expression::parse(c.text);
    const Jet j = e.evaluate(c.t);
    EXPECT_FALSE(std::isfinite(j.v) && std::isfinite(j.d) && std::isfinite(j.dd)) << c.text;
    try {
      e.evaluateChecked(c.t);
      ADD_FAILURE() << c.text << " at t = " << c.t << " did not throw";
    } catch (const ExpressionError& err) {
      EXPECT_EQ(err.column(), c.column) << c.text << ": " << err.what();
      EXPECT_NE(err.detail().find(c.message), std::string::npos)
          << c.text << ": got '" << err.detail() << "'";
    }
  }
  // NaN inside min/max propagates instead of being hidden by the comparison.
  EXPECT_TRUE(std::isnan(Expression::parse("max(log(t), 1)").evaluate(-1.0).v));
  EXPECT_THROW(Expression::parse("t").evaluateChecked(std::nan("")), ExpressionError);
}

}  // namespace
}  // namespace kinviz

// floor, mod and clamp are piecewise smooth: values as in the piece, derivatives of the piece.
TEST(ExpressionPiecewise, FloorModClamp) {
  const kinviz::Expression f = kinviz::Expression::parse("floor(t/2)");
  EXPECT_EQ(f.evaluate(3.9).v, 1.0);
  EXPECT_EQ(f.evaluate(-0.5).v, -1.0);
  EXPECT_EQ(f.evaluate(3.9).d, 0.0);

  const kinviz::Expression m = kinviz::Expression::parse("mod(t^2, 3)");
  const kinviz::Jet j = m.evaluate(2.0);  // 4 mod 3 = 1, d/dt t^2 = 2t = 4, second 2
  EXPECT_NEAR(j.v, 1.0, 1e-15);
  EXPECT_NEAR(j.d, 4.0, 1e-15);
  EXPECT_NEAR(j.dd, 2.0, 1e-15);
  EXPECT_NEAR(kinviz::Expression::parse("mod(t, 0.8)").evaluate(-0.1).v, 0.7, 1e-15);
  EXPECT_NEAR(kinviz::Expression::parse("mod(t, -2)").evaluate(3.0).v, -1.0, 1e-15);

  const kinviz::Expression c = kinviz::Expression::parse("clamp(3*t, -1, 2)");
  EXPECT_EQ(c.evaluate(0.1).d, 3.0);
  EXPECT_EQ(c.evaluate(5.0).v, 2.0);
  EXPECT_EQ(c.evaluate(5.0).d, 0.0);
  EXPECT_EQ(c.evaluate(-5.0).v, -1.0);
  EXPECT_EQ(kinviz::Expression::parse("clamp(1, 2, 3)").instructionCount(), 1u);
  EXPECT_THROW(kinviz::Expression::parse("clamp(t, 1)"), kinviz::ExpressionError);
}

namespace kinviz {
namespace {

// `deg` is a unit of the grammar that binds to the number before it, and a reserved constant;
// not a suffix stripped from the text.
TEST(Expression, DegreesAreAUnitAndAConstant) {
  const double deg = std::numbers::pi / 180.0;
  const std::vector<std::pair<std::string, double>> cases = {
      {"30*deg", 30 * deg},         {"30 deg", 30 * deg},         {"30deg", 30 * deg},
      {"-90deg", -90 * deg},        {"(10 + 20)*deg", 30 * deg},  {"1 + 2 deg", 1 + 2 * deg},
      {"90\xC2\xB0", 90 * deg},     {"2*deg + 1", 2 * deg + 1.0}, {"deg", deg},
      {"30 deg + 1", 30 * deg + 1}, {"-30 deg", -kPi / 6},        {"1.5e1 deg", 15 * deg},
      {"cos(60 deg)", 0.5},
  };
  for (const auto& [text, value] : cases)
    EXPECT_DOUBLE_EQ(Expression::parse(text).value(0.0), value) << text;
  // The literal and its unit are one constant, folded when parsing: exactly value * pi/180.
  for (const char* text : {"30 deg", "-30 deg", "1.5e1 deg", "60\xC2\xB0"}) {
    const Expression e = Expression::parse(text);
    EXPECT_EQ(e.instructionCount(), 1u) << text;
  }
  EXPECT_EQ(Expression::parse("30 deg").value(0.0), 30 * deg);
  EXPECT_EQ(Expression::parse("-30 deg").value(0.0), -(30 * deg));
  EXPECT_EQ(Expression::parse("1.5e1 deg").value(0.0), 15 * deg);
  EXPECT_EQ(Expression::parse("(10 + 20)*deg").value(0.0), 30 * deg);
  // 20 deg + 0.4 sin t: a constant offset in degrees, the motion in radians.
  for (double t : {0.0, 0.7, 2.0}) {
    expectJetNear(Expression::parse("20 deg + 0.4*sin(t)").evaluate(t),
                  20 * deg + 0.4 * std::sin(t), 0.4 * std::cos(t), -0.4 * std::sin(t), 1e-15,
                  "20 deg + 0.4*sin(t)");
    // 0.5 t + 30 deg: q' = 0.5 rad/s, not 0.5 deg/s.
    const Jet j = Expression::parse("0.5*t + 30 deg").evaluate(t);
    EXPECT_EQ(j.v, 0.5 * t + 30 * deg);
    EXPECT_EQ(j.d, 0.5);
    EXPECT_EQ(j.dd, 0.0);
    // r cos(60 deg + t) with a parameter r = 2.
    expectJetNear(Expression::parse("r*cos(60 deg + t)", {{"r", 2.0}}).evaluate(t),
                  2 * std::cos(kPi / 3 + t), -2 * std::sin(kPi / 3 + t), -2 * std::cos(kPi / 3 + t),
                  1e-15, "r*cos(60 deg + t)");
  }
  EXPECT_DOUBLE_EQ(Expression::parse("r*cos(60 deg)", {{"r", 2.0}}).value(0.0), 1.0);
  // A motion in degrees is written with the constant: (30*t)*deg, 30*t*deg.
  const Jet j = Expression::parse("(30*t)*deg").evaluate(2.0);
  EXPECT_DOUBLE_EQ(j.v, 60 * deg);
  EXPECT_DOUBLE_EQ(j.d, 30 * deg);
  EXPECT_DOUBLE_EQ(Expression::parse("deg*t").evaluate(2.0).d, deg);
  // A parameter whose name ends in deg is a name like any other.
  EXPECT_EQ(Expression::parse("adeg", {{"adeg", 5.0}}).value(0.0), 5.0);
  EXPECT_DOUBLE_EQ(Expression::parse("adeg*deg", {{"adeg", 5.0}}).value(0.0), 5 * deg);
  EXPECT_THROW(Expression::parse("a", {{"adeg", 5.0}}), ExpressionError);
  // deg is reserved; "degx" is not the unit.
  EXPECT_THROW(Expression::parse("deg", {{"deg", 2.0}}), ExpressionError);
  EXPECT_THROW(Expression::parse("30 degx"), ExpressionError);
}

// A unit after a name, a call or a parenthesis is an error at the unit: it converts a number.
TEST(Expression, DegreesAfterSomethingOtherThanANumberAreAnError) {
  const std::string message =
      "'deg' must follow a number (as in 30 deg); write (EXPR)*deg to convert an expression";
  const std::vector<ErrorCase> cases = {
      {"(45 + 15) deg", 11, message},
      {"x deg", 3, message},
      {"30*t deg", 6, message},
      {"2*sin(t) deg", 10, message},
      {"pi deg", 4, message},
      {"deg deg", 5, message},
      {"30 deg deg", 8, message},
      {"2^t deg + 1", 5, message},
      {"x\xC2\xB0", 2,
       "'\xC2\xB0' must follow a number (as in 30\xC2\xB0); write (EXPR)*deg to convert an "
       "expression"},
  };
  for (const ErrorCase& c : cases) {
    const ExpressionError e = parseError(c.text, {{"x", 1.0}});
    EXPECT_EQ(e.column(), c.column) << c.text << ": " << e.what();
    EXPECT_EQ(e.detail(), c.message) << c.text;
  }
}

}  // namespace
}  // namespace kinviz
