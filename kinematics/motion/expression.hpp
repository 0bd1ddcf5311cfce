#pragma once
// Motion expressions: closed-form functions of time t written in scene files, such as
// "pi/4 + 0.5*sin(2*t)" or "a1 * cos(w*t)^2", compiled once into a flat instruction array and
// evaluated to a Jet (value and exact first and second time derivatives, forward-mode AD).
//
// Grammar (lowest to highest precedence):
//   expression := sum
//   sum     := product (('+' | '-') product)*
//   product := signed (('*' | '/') signed)*
//   signed  := ('-' | '+') signed | power
//   power   := primary ('^' signed)?        right-associative, binds tighter than unary minus:
//                                           -2^2 = -4, 2^3^2 = 2^9, 2^-1 = 0.5
//   primary := number unit? | name | name '(' sum (',' sum)* ')' | '(' sum ')'
//   unit    := 'deg' | '°'                  degrees: the number just before it times pi/180,
//                                           as a physicist reads "20 deg + 0.4*sin(t)",
//                                           "r*cos(60 deg)", "-30 deg" (= -(30 deg)),
//                                           "1.5e1 deg" and "90°"; a unit after a name, a call
//                                           or ')' is an error: write "(a + b)*deg", "x*deg"
// Numbers: 123, 1.5, 1e-3, .5, 5.  Names: t (time), pi, e, deg (= pi/180; these four are
// reserved), and the scene parameters given at parse time (a parameter "adeg" is just a name).
// Functions: sin cos tan asin acos atan atan2(y, x) sinh cosh tanh sqrt exp log abs sign min(a, b)
// max(a, b) pow(a, b) floor(x) mod(x, y) (floored: the sign of y) clamp(x, lo, hi). floor and mod
// are piecewise: their derivatives are those of the piece (floor: 0; mod(a, b): a - k b with k =
// floor(a / b)).
//
// Parameters are bound when parsing and folded into constants together with every constant
// sub-expression; to change a parameter, parse the text again.
//
// Expressions of a state (joint force laws, force_law.hpp) are parsed with ExpressionSymbols:
// names of state variables (read at evaluation from an ExpressionHost, as constants in t: their
// Jet derivatives are the partial time derivatives at a fixed state), host functions with a
// fixed number of arguments (the first ones may be names, passed as their index), and names
// with dots ("link1.angle"). Without symbols none of that parses.
//
// Derivatives at points where a function is not differentiable (a one-sided choice, never NaN):
//   abs(u) at u = 0        derivatives of +u (the branch u >= 0);
//   min(a, b), max(a, b)   on a tie, the first argument's derivatives;
//   sign(u)                derivatives 0 everywhere (sign(0) = 0);
//   sqrt(u), u^c (0 < c < 1) at u = 0, asin/acos at u = +-1, where the derivative is infinite:
//                          +-infinity when the argument moves (u' != 0), e.g. sqrt(t) at 0 gives
//                          {0, +inf, -inf}; +infinity when u' = 0 leaves them undetermined, e.g.
//                          sqrt(t^2) at 0 (a kink) gives {0, +inf, +inf};
//   u^c (c > 1, not an integer) at u = 0: the finite limits, e.g. (t^2)^1.5 at 0 gives {0, 0, 0};
//   atan2(0, 0)            value as std::atan2, derivatives +infinity.
// Domain errors (log of a negative number, asin(2), a negative base with a non-integer exponent,
// division by zero) make evaluate() return non-finite values, as IEEE arithmetic does;
// evaluateChecked() instead throws an ExpressionError naming the operation and its column.
// A variable exponent uses a^b = exp(b log a) and so needs a > 0; an integer-valued constant
// exponent works for every base, e.g. (-2)^3 = -8 and t^2 at t < 0.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "kinematics/motion/jet.hpp"

namespace kinviz {

/// Error in an expression: a parse error or a failed checked evaluation, with its 1-based column.
class ExpressionError : public std::runtime_error {
 public:
  /// Builds the error; what() reads "column C: DETAIL in 'TEXT'".
  ExpressionError(std::string detail, std::string_view text, int column);

  /// 1-based column (in characters) inside the expression text where the problem is.
  int column() const { return column_; }
  /// The message without the column and the expression text.
  const std::string& detail() const { return detail_; }
  /// The expression text the error is about.
  const std::string& text() const { return text_; }

 private:
  std::string detail_;
  std::string text_;
  int column_;
};

/// Scene parameters by name, as handed to Expression::parse.
using ParameterMap = std::map<std::string, double, std::less<>>;
/// Looks a scene parameter up by name; std::nullopt when there is no such parameter.
using ParameterLookup = std::function<std::optional<double>(std::string_view)>;

/// A function an expression of a state may call, evaluated by the ExpressionHost.
struct ExpressionFunction {
  std::string name;
  int arity = 1;            ///< exact number of arguments
  int names = 0;            ///< the first `names` arguments are names (ExpressionSymbols::name)
  int time_only_from = -1;  ///< arguments from this index on may read t and parameters only
  std::string usage;        ///< how it is called, for messages: "gravity(coordinate)"
};

/// What an expression of a state may name besides t, the constants and the parameters.
struct ExpressionSymbols {
  /// A state variable's slot by name, or std::nullopt.
  std::function<std::optional<int>(std::string_view)> variable;
  /// A name argument's index by name (e.g. a coordinate), or std::nullopt.
  std::function<std::optional<int>(std::string_view)> name;
  std::vector<std::string> variableNames;   ///< for "did you mean"
  std::vector<std::string> nameCandidates;  ///< for "did you mean" on name arguments
  std::string variableKinds;  ///< for "unknown name" messages, e.g. "a coordinate, NAME_dot"
  std::string nameKind;       ///< what a name argument is, e.g. "coordinate"
  /// Variables that are functions of t and the parameters alone (their Jets carry the exact
  /// time derivatives), so they may stand in time-only arguments; none when empty.
  std::function<bool(int slot)> timeOnly;
  std::vector<ExpressionFunction> functions;  ///< called by index in this list
};

/// Supplies the state variables and host functions while an expression of a state runs.
class ExpressionHost {
 public:
  /// The value of state variable `slot`.
  virtual Jet variable(int slot) = 0;
  /// Host function `function` (index in ExpressionSymbols::functions) of `count` arguments;
  /// name arguments arrive as their index (in .v).
  virtual Jet call(int function, const Jet* args, int count) = 0;

 protected:
  ~ExpressionHost() = default;
};

/// A compiled expression of time t; a small copyable value type. Default: the constant 0.
class Expression {
 public:
  /// The constant expression "0".
  Expression();

  /// Parses text with the given parameters; throws ExpressionError on any syntax or name error.
  static Expression parse(std::string_view text, const ParameterMap& parameters = {});
  /// Parses text with parameters from lookup; knownNames feed the "did you mean" suggestions.
  static Expression parseWith(std::string_view text, const ParameterLookup& lookup,
                              const std::vector<std::string>& knownNames = {});
  /// Parses an expression of a state: also the variables and functions of `symbols`.
  static Expression parseWith(std::string_view text, const ParameterLookup& lookup,
                              const std::vector<std::string>& knownNames,
                              const ExpressionSymbols& symbols);

  /// f(t), f'(t), f''(t); never allocates. Non-finite results signal a domain error (see top).
  Jet evaluate(double t) const;
  /// Like evaluate, but throws ExpressionError (with the column of the failing operation) as
  /// soon as any operation produces a non-finite value or derivative.
  Jet evaluateChecked(double t) const;
  /// f(t) alone (the same number as evaluate(t).v).
  double value(double t) const { return evaluate(t).v; }
  /// An expression of a state at time t: variables and host functions come from `host`.
  Jet evaluate(double t, ExpressionHost& host) const;
  /// Like evaluate(t, host) with the checks of evaluateChecked.
  Jet evaluateChecked(double t, ExpressionHost& host) const;

  /// True when the compiled program still reads t (false for constants, e.g. "pi/4 + k").
  bool dependsOnTime() const { return dependsOnTime_; }
  /// True when the program reads state variables or calls host functions.
  bool dependsOnState() const { return dependsOnState_; }
  /// The source text as given to parse.
  std::string_view text() const { return text_; }
  /// Names of the scene parameters the text uses, sorted, each once.
  const std::vector<std::string>& parameterNames() const { return parameterNames_; }
  /// Number of instructions after constant folding (1 for a constant expression).
  std::size_t instructionCount() const { return code_.size(); }

  /// Opcodes of the compiled program (an implementation detail, public for the .cpp helpers).
  enum class Op : std::uint8_t;
  /// One instruction: an opcode with an immediate (constant, exponent) and its source column.
  struct Instruction {
    double imm = 0.0;
    std::int32_t column = 1;
    Op op{};
    std::uint16_t count = 0;  ///< host calls: the number of arguments
  };

 private:
  friend class ExpressionParser;
  template <bool kChecked>
  Jet run(double t, ExpressionHost* host) const;

  std::string text_;
  std::vector<Instruction> code_;
  std::vector<std::string> parameterNames_;
  int maxStack_ = 1;
  bool dependsOnTime_ = false;
  bool dependsOnState_ = false;
};

}  // namespace kinviz
