#include "kinematics/expression.hpp"

#include "kinematics/did_you_mean.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <set>
#include <utility>

namespace kinviz {

enum class Expression::Op : std::uint8_t {
  // Leaves: push one value.
  kConst,  // imm
  kTime,   // t
  kVar,    // state variable imm (ExpressionHost::variable)
  // Host call: pops count - 1 values, replaces the top (ExpressionHost::call, function imm).
  kHost,
  // Unary: replace the top value.
  kNeg,
  kAddC,    // x + imm
  kMulC,    // x * imm
  kDivC,    // x / imm
  kRSubC,   // imm - x
  kRDivC,   // imm / x
  kPowInt,  // x ^ imm, imm an integer
  kPowC,    // x ^ imm, imm not an integer
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kSinh,
  kCosh,
  kTanh,
  kSqrt,
  kExp,
  kLog,
  kAbs,
  kSign,
  kFloor,
  // Binary: pop b, replace a by a (op) b.
  kAdd,
  kSub,
  kMul,
  kDiv,
  kPow,
  kAtan2,
  kMin,
  kMax,
  kMod,
};

namespace {

using Op = Expression::Op;
using Instruction = Expression::Instruction;

constexpr int kMaxStack = 64;     // evaluation stack slots (on the C++ stack, no allocation)
constexpr int kMaxNesting = 200;  // parser recursion depth
constexpr double kDegree = std::numbers::pi / 180.0;  // the unit deg, in rad
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool isLeaf(Op op) {
  return op == Op::kConst || op == Op::kTime || op == Op::kVar;
}
bool isBinary(Op op) {
  return op >= Op::kAdd;
}

// ---------------------------------------------------------------------------------------------
// Jet arithmetic beyond jet.hpp (whose sqrt, asin, acos, pow and atan2 handle the singular
// points): the piecewise and integer-power operations of the language.

// u^n by repeated squaring, n >= 0.
double integerPower(double u, long long n) {
  double result = 1.0;
  while (n > 0) {
    if (n & 1) result *= u;
    u *= u;
    n >>= 1;
  }
  return result;
}

// a^n for an integer n: valid for every base, including negative ones.
Jet powIntJet(Jet a, double exponent) {
  const auto n = static_cast<long long>(exponent);
  if (n == 0) return Jet::constant(1.0);
  if (n == 1) return a;
  if (n >= 2) {
    const double p = integerPower(a.v, n - 2);  // u^(n-2)
    const double nd = static_cast<double>(n);
    return chain(a, p * a.v * a.v, nd * p * a.v, nd * (nd - 1.0) * p);
  }
  return chain(a, std::pow(a.v, exponent), exponent * std::pow(a.v, exponent - 1.0),
               exponent * (exponent - 1.0) * std::pow(a.v, exponent - 2.0));
}

// a^b = exp(b log a) for a non-constant exponent: needs a > 0.
Jet powJet(Jet a, Jet b) {
  if (!(a.v > 0.0)) return {kNaN, kNaN, kNaN};
  const double inv = 1.0 / a.v;
  const Jet log_a = chain(a, std::log(a.v), inv, -inv * inv);
  const double g = std::pow(a.v, b.v);
  return chain(b * log_a, g, g, g);
}

Jet absJet(Jet a) {
  if (a.v < 0.0) return -a;
  return {std::fabs(a.v), a.d, a.dd};
}

Jet signJet(Jet a) {
  if (std::isnan(a.v)) return {kNaN, 0.0, 0.0};
  return Jet::constant(a.v > 0.0 ? 1.0 : (a.v < 0.0 ? -1.0 : 0.0));
}

// floor(u): piecewise constant, so both derivatives are 0 (at a jump: the right-hand value).
Jet floorJet(Jet a) {
  if (std::isnan(a.v)) return {kNaN, 0.0, 0.0};
  return Jet::constant(std::floor(a.v));
}

// mod(a, b) = a - b floor(a / b): the floored remainder, with the sign of b. Between jumps
// floor(a / b) is constant k, so the derivatives are those of a - k b.
Jet modJet(Jet a, Jet b) {
  if (b.v == 0.0 || std::isnan(a.v) || std::isnan(b.v)) return {kNaN, kNaN, kNaN};
  const double k = std::floor(a.v / b.v);
  Jet r = a - k * b;
  // Rounding can leave the value a hair outside [0, b): keep the documented range.
  if ((b.v > 0.0 && r.v >= b.v) || (b.v < 0.0 && r.v <= b.v)) r.v -= b.v;
  return r;
}

Jet minJet(Jet a, Jet b) {
  if (std::isnan(a.v) || std::isnan(b.v)) return {kNaN, kNaN, kNaN};
  return a.v <= b.v ? a : b;
}

Jet maxJet(Jet a, Jet b) {
  if (std::isnan(a.v) || std::isnan(b.v)) return {kNaN, kNaN, kNaN};
  return a.v >= b.v ? a : b;
}

// One unary instruction applied to a (imm is the instruction's immediate).
[[gnu::always_inline]] inline Jet applyUnary(Op op, Jet a, double imm) {
  switch (op) {
    case Op::kNeg:
      return -a;
    case Op::kAddC:
      return {a.v + imm, a.d, a.dd};
    case Op::kMulC:
      return {a.v * imm, a.d * imm, a.dd * imm};
    case Op::kDivC:
      return {a.v / imm, a.d / imm, a.dd / imm};
    case Op::kRSubC:
      return {imm - a.v, -a.d, -a.dd};
    case Op::kRDivC:
      return Jet::constant(imm) / a;
    case Op::kPowInt:
      return powIntJet(a, imm);
    case Op::kPowC:
      return pow(a, imm);
    case Op::kSin:
      return sin(a);
    case Op::kCos:
      return cos(a);
    case Op::kTan:
      return tan(a);
    case Op::kAsin:
      return asin(a);
    case Op::kAcos:
      return acos(a);
    case Op::kAtan:
      return atan(a);
    case Op::kSinh:
      return sinh(a);
    case Op::kCosh:
      return cosh(a);
    case Op::kTanh:
      return tanh(a);
    case Op::kSqrt:
      return sqrt(a);
    case Op::kExp:
      return exp(a);
    case Op::kLog:
      return log(a);
    case Op::kAbs:
      return absJet(a);
    case Op::kSign:
      return signJet(a);
    case Op::kFloor:
      return floorJet(a);
    default:
      break;
  }
  assert(false && "applyUnary called with a non-unary opcode");
  return a;
}

// One binary instruction applied to a (op) b.
[[gnu::always_inline]] inline Jet applyBinary(Op op, Jet a, Jet b) {
  switch (op) {
    case Op::kAdd:
      return a + b;
    case Op::kSub:
      return a - b;
    case Op::kMul:
      return a * b;
    case Op::kDiv:
      return a / b;
    case Op::kPow:
      return powJet(a, b);
    case Op::kAtan2:
      return atan2(a, b);
    case Op::kMin:
      return minJet(a, b);
    case Op::kMax:
      return maxJet(a, b);
    case Op::kMod:
      return modJet(a, b);
    default:
      break;
  }
  assert(false && "applyBinary called with a non-binary opcode");
  return a;
}

bool isFinite(Jet j) {
  return std::isfinite(j.v) && std::isfinite(j.d) && std::isfinite(j.dd);
}

// ---------------------------------------------------------------------------------------------
// Names.

struct FunctionInfo {
  std::string_view name;
  Op op;
  int arity;
};

constexpr std::array<FunctionInfo, 21> kFunctions{{
    {"abs", Op::kAbs, 1},     {"clamp", Op::kMin, 3},  // clamp(x, lo, hi) = min(max(x, lo), hi)
    {"floor", Op::kFloor, 1}, {"mod", Op::kMod, 2},   {"acos", Op::kAcos, 1},
    {"asin", Op::kAsin, 1},   {"atan", Op::kAtan, 1}, {"atan2", Op::kAtan2, 2},
    {"cos", Op::kCos, 1},     {"cosh", Op::kCosh, 1}, {"exp", Op::kExp, 1},
    {"log", Op::kLog, 1},     {"max", Op::kMax, 2},   {"min", Op::kMin, 2},
    {"pow", Op::kPow, 2},     {"sign", Op::kSign, 1}, {"sin", Op::kSin, 1},
    {"sinh", Op::kSinh, 1},   {"sqrt", Op::kSqrt, 1}, {"tan", Op::kTan, 1},
    {"tanh", Op::kTanh, 1},
}};

const FunctionInfo* findFunction(std::string_view name) {
  for (const FunctionInfo& f : kFunctions) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

bool isReservedName(std::string_view name) {
  return name == "t" || name == "pi" || name == "e" || name == "deg";
}

std::string_view opName(Op op) {
  switch (op) {
    case Op::kNeg:
      return "unary '-'";
    case Op::kAdd:
    case Op::kAddC:
      return "'+'";
    case Op::kSub:
    case Op::kRSubC:
      return "'-'";
    case Op::kMul:
    case Op::kMulC:
      return "'*'";
    case Op::kDiv:
    case Op::kDivC:
    case Op::kRDivC:
      return "'/'";
    case Op::kPow:
    case Op::kPowInt:
    case Op::kPowC:
      return "power";
    default:
      break;
  }
  for (const FunctionInfo& f : kFunctions) {
    if (f.op == op) return f.name;
  }
  return "?";
}

std::string formatNumber(double x) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), r.ptr);
}

// 1-based column in characters (UTF-8 code points) of byte offset pos in text.
int columnOf(std::string_view text, std::size_t pos) {
  int column = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;
  }
  return column;
}

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isNameStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool isNameChar(char c) {
  return isNameStart(c) || isDigit(c);
}
bool isGrammarChar(char c) {
  return isNameChar(c) || c == '.' || c == '+' || c == '-' || c == '*' || c == '/' || c == '^' ||
         c == '(' || c == ')' || c == ',';
}

// Why an operation produced a non-finite result from finite operands.
std::string describeFailure(Op op, Jet a, Jet b, double imm, Jet r) {
  const std::string name(opName(op));
  const std::string x = formatNumber(a.v);
  const bool value_ok = std::isfinite(r.v);
  switch (op) {
    case Op::kDiv:
      if (b.v == 0.0) return "division by zero";
      break;
    case Op::kDivC:
      if (imm == 0.0) return "division by zero";
      break;
    case Op::kRDivC:
      if (a.v == 0.0) return "division by zero";
      break;
    case Op::kLog:
      if (a.v < 0.0) return "log of " + x + " is undefined (expects a positive argument)";
      if (a.v == 0.0) return "log of 0 is -infinity (expects a positive argument)";
      break;
    case Op::kSqrt:
      if (a.v < 0.0) return "sqrt of " + x + " is undefined (expects an argument >= 0)";
      if (value_ok) return "sqrt is not differentiable at 0 (infinite derivative)";
      break;
    case Op::kAsin:
    case Op::kAcos:
      if (std::fabs(a.v) > 1.0) {
        return name + " of " + x + " is undefined (expects an argument in [-1, 1])";
      }
      if (value_ok) return name + " is not differentiable at " + x + " (infinite derivative)";
      break;
    case Op::kPowC:
      if (a.v < 0.0) {
        return "power: negative base " + x + " with the non-integer exponent " + formatNumber(imm) +
               " is undefined";
      }
      [[fallthrough]];
    case Op::kPowInt:
      if (a.v == 0.0 && imm < 0.0) return "power: 0 raised to a negative exponent is infinite";
      if (a.v == 0.0 && value_ok) {
        return "power: u^" + formatNumber(imm) + " is not differentiable at u = 0";
      }
      break;
    case Op::kPow:
      if (!(a.v > 0.0)) {
        return "power with a non-constant exponent needs a positive base (a^b = exp(b log a)), "
               "got base " +
               x;
      }
      break;
    case Op::kAtan2:
      if (a.v == 0.0 && b.v == 0.0) return "atan2(0, 0): the angle has no derivative at the origin";
      break;
    default:
      break;
  }
  const std::string what = value_ok ? "a non-finite derivative" : "a non-finite value";
  return name + " gives " + what + " (" + formatNumber(r.v) + ", " + formatNumber(r.d) + ", " +
         formatNumber(r.dd) + ")";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// ExpressionError

ExpressionError::ExpressionError(std::string detail, std::string_view text, int column)
    : std::runtime_error("column " + std::to_string(column) + ": " + detail + " in '" +
                         std::string(text) + "'"),
      detail_(std::move(detail)),
      text_(text),
      column_(column) {}

// ---------------------------------------------------------------------------------------------
// Parser: recursive descent emitting postfix code with constant folding as it goes.

class ExpressionParser {
 public:
  ExpressionParser(std::string_view text, const ParameterLookup& lookup,
                   const std::vector<std::string>& known_names,
                   const ExpressionSymbols* symbols = nullptr)
      : text_(text), lookup_(lookup), knownNames_(known_names), symbols_(symbols) {}

  Expression parse() {
    skipSpace();
    if (pos_ == text_.size()) fail(pos_, "empty expression, expected a number, name or '('");
    const std::size_t start = parseSum();
    skipSpace();
    parseDegreeSuffix(start);
    if (pos_ != text_.size()) failTrailing();

    Expression e;
    e.text_ = std::string(text_);
    e.code_ = std::move(code_);
    e.parameterNames_.assign(used_.begin(), used_.end());
    int depth = 0;
    int max_depth = 0;
    for (const Instruction& in : e.code_) {
      if (isLeaf(in.op)) ++depth;
      if (isBinary(in.op)) --depth;
      if (in.op == Op::kHost) depth -= int(in.count) - 1;
      max_depth = std::max(max_depth, depth);
      if (in.op == Op::kTime) e.dependsOnTime_ = true;
      if (in.op == Op::kVar || in.op == Op::kHost) e.dependsOnState_ = true;
    }
    assert(depth == 1 && "postfix code must leave exactly one value");
    if (max_depth > kMaxStack) {
      fail(0, "expression too complex: it needs " + std::to_string(max_depth) +
                  " evaluation stack slots, at most " + std::to_string(kMaxStack) +
                  " are supported");
    }
    e.maxStack_ = max_depth;
    return e;
  }

 private:
  // Every parse function emits the code of one sub-expression at the end of code_ and returns
  // the index where it starts.

  // A trailing unit "deg" or "°" after the whole expression: multiply it by pi/180.
  void parseDegreeSuffix(std::size_t start) {
    const std::string_view rest = text_.substr(pos_);
    std::size_t length = 0;
    if (rest.substr(0, 3) == "deg" && (rest.size() == 3 || !isNameChar(rest[3]))) length = 3;
    if (rest.substr(0, 2) == "\xC2\xB0") length = 2;  // U+00B0 DEGREE SIGN in UTF-8
    if (length == 0) return;
    const int column = columnAt(pos_);
    pos_ += length;
    skipSpace();
    emitConst(kDegree, column);
    emitBinary(Op::kMul, start, code_.size() - 1, column);
  }

  std::size_t parseSum() {
    const std::size_t start = parseProduct();
    for (;;) {
      skipSpace();
      const char c = peek();
      if (c != '+' && c != '-') return start;
      const int column = columnAt(pos_);
      ++pos_;
      const std::size_t right = parseProduct();
      emitBinary(c == '+' ? Op::kAdd : Op::kSub, start, right, column);
    }
  }

  std::size_t parseProduct() {
    const std::size_t start = parseSigned();
    for (;;) {
      skipSpace();
      const char c = peek();
      if (c != '*' && c != '/') return start;
      const int column = columnAt(pos_);
      ++pos_;
      const std::size_t right = parseSigned();
      emitBinary(c == '*' ? Op::kMul : Op::kDiv, start, right, column);
    }
  }

  std::size_t parseSigned() {
    skipSpace();
    const char c = peek();
    if (c != '-' && c != '+') return parsePower();
    const int column = columnAt(pos_);
    ++pos_;
    enter();
    const std::size_t start = parseSigned();
    leave();
    if (c == '-') emitUnary(Op::kNeg, start, 0.0, column);
    return start;
  }

  std::size_t parsePower() {
    const std::size_t start = parsePrimary();
    skipSpace();
    if (peek() != '^') return start;
    const int column = columnAt(pos_);
    ++pos_;
    enter();
    const std::size_t right = parseSigned();
    leave();
    emitBinary(Op::kPow, start, right, column);
    return start;
  }

  std::size_t parsePrimary() {
    skipSpace();
    const std::size_t start = code_.size();
    if (pos_ == text_.size()) {
      fail(pos_, "unexpected end of expression, expected a number, name or '('");
    }
    const char c = text_[pos_];
    if (isDigit(c) || c == '.') {
      parseNumber();
      return start;
    }
    if (isNameStart(c)) {
      parseName();
      return start;
    }
    if (c == '(') {
      const std::size_t open = pos_;
      ++pos_;
      enter();
      parseSum();
      leave();
      expectClose(open, "')'");
      return start;
    }
    if (!isGrammarChar(c)) failCharacter();
    std::string detail = "unexpected '" + std::string(1, c) + "', expected a number, name or '('";
    if (c == '*' && pos_ > 0 && text_[pos_ - 1] == '*') detail += " (write powers with '^')";
    fail(pos_, detail);
  }

  void parseNumber() {
    const std::size_t begin = pos_;
    bool digits = false;
    while (pos_ < text_.size() && isDigit(text_[pos_])) ++pos_, digits = true;
    if (peek() == '.') {
      ++pos_;
      while (pos_ < text_.size() && isDigit(text_[pos_])) ++pos_, digits = true;
    }
    if (!digits) fail(begin, "malformed number '.', expected digits");
    if (peek() == 'e' || peek() == 'E') {
      std::size_t p = pos_ + 1;
      if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) ++p;
      if (p >= text_.size() || !isDigit(text_[p])) {
        fail(begin, "malformed number '" + std::string(text_.substr(begin, p - begin)) +
                        "', expected digits after the exponent '" + text_[pos_] + "'");
      }
      while (p < text_.size() && isDigit(text_[p])) ++p;
      pos_ = p;
    }
    double value = 0.0;
    const auto r = std::from_chars(text_.data() + begin, text_.data() + pos_, value);
    if (r.ec == std::errc::result_out_of_range) {
      fail(begin, "number '" + std::string(text_.substr(begin, pos_ - begin)) +
                      "' is out of the range of a double");
    }
    assert(r.ec == std::errc() && r.ptr == text_.data() + pos_ && "number scanned but not read");
    emitConst(value, columnAt(begin));
  }

  // A name; with symbols also a dotted one ("link1.angle_dot").
  std::string_view scanName() {
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
    while (symbols_ && peek() == '.' && pos_ + 1 < text_.size() && isNameStart(text_[pos_ + 1])) {
      ++pos_;
      while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
    }
    return text_.substr(begin, pos_ - begin);
  }

  void parseName() {
    const std::size_t begin = pos_;
    const std::string_view name = scanName();
    const int column = columnAt(begin);
    skipSpace();
    if (peek() == '(') {
      parseCall(name, begin, column);
      return;
    }
    if (isReservedName(name)) {
      if (lookup_ && lookup_(name).has_value()) {
        fail(begin,
             "'" + std::string(name) +
                 "' is reserved (t is time, pi, e and deg are constants) but is also a scene "
                 "parameter; rename the parameter");
      }
      if (name == "t") {
        code_.push_back({0.0, column, Op::kTime});
      } else {
        emitConst(name == "pi"  ? std::numbers::pi
                  : name == "e" ? std::numbers::e
                                : kDegree,
                  column);
      }
      return;
    }
    if (symbols_ && symbols_->variable) {
      if (const std::optional<int> slot = symbols_->variable(name)) {
        if (lookup_ && lookup_(name).has_value()) {
          fail(begin, "'" + std::string(name) + "' is both a scene parameter and " +
                          symbols_->variableKinds + "; rename the parameter");
        }
        code_.push_back({double(*slot), column, Op::kVar});
        return;
      }
    }
    if (lookup_) {
      if (const std::optional<double> value = lookup_(name)) {
        if (!std::isfinite(*value)) {
          fail(begin, "parameter '" + std::string(name) + "' is not a finite number (" +
                          formatNumber(*value) + ")");
        }
        used_.emplace(name);
        emitConst(*value, column);
        return;
      }
    }
    if (findFunction(name) != nullptr) {
      fail(begin, "function '" + std::string(name) + "' needs an argument list, as in " +
                      std::string(name) + "(t)");
    }
    std::vector<std::string> candidates = knownNames_;
    candidates.insert(candidates.end(), {"t", "pi", "e"});
    if (symbols_) {
      candidates.insert(candidates.end(), symbols_->variableNames.begin(),
                        symbols_->variableNames.end());
    }
    if (std::find(candidates.begin(), candidates.end(), "deg") == candidates.end())
      candidates.emplace_back("deg");
    const std::string suggestion = closestName(name, candidates).value_or("");
    if (!suggestion.empty()) {
      fail(begin, "unknown name '" + std::string(name) + "' (did you mean '" + suggestion + "'?)");
    }
    fail(begin, "unknown name '" + std::string(name) + "', expected t, pi, e, a scene parameter" +
                    (symbols_ ? ", " + symbols_->variableKinds : std::string()) +
                    " or a function call");
  }

  const ExpressionFunction* findHostFunction(std::string_view name, int& index) const {
    if (!symbols_) return nullptr;
    for (std::size_t i = 0; i < symbols_->functions.size(); ++i) {
      if (symbols_->functions[i].name == name) {
        index = int(i);
        return &symbols_->functions[i];
      }
    }
    return nullptr;
  }

  // A host function call: name arguments become their index, the others expressions.
  void parseHostCall(const ExpressionFunction& f, int index, std::size_t name_begin, int column) {
    const std::size_t open = pos_;
    ++pos_;  // '('
    enter();
    int count = 0;
    skipSpace();
    if (peek() != ')') {
      for (;;) {
        skipSpace();
        const std::size_t arg_begin = pos_;
        if (count < f.names) {
          if (!isNameStart(peek())) {
            fail(arg_begin, "expected a " + symbols_->nameKind + " name as argument " +
                                std::to_string(count + 1) + " of " + f.usage);
          }
          const std::string_view arg = scanName();
          const std::optional<int> k = symbols_->name ? symbols_->name(arg) : std::nullopt;
          if (!k) {
            fail(arg_begin, "'" + std::string(arg) + "' is not a " + symbols_->nameKind +
                                " (argument " + std::to_string(count + 1) + " of " + f.usage + ")" +
                                didYouMean(arg, symbols_->nameCandidates));
          }
          emitConst(double(*k), columnAt(arg_begin));
        } else {
          const std::size_t start = parseSum();
          if (f.time_only_from >= 0 && count >= f.time_only_from) {
            for (std::size_t i = start; i < code_.size(); ++i) {
              const bool timeOnlyVar = code_[i].op == Op::kVar && symbols_->timeOnly &&
                                       symbols_->timeOnly(int(code_[i].imm));
              if ((code_[i].op == Op::kVar && !timeOnlyVar) || code_[i].op == Op::kHost) {
                fail(arg_begin, "argument " + std::to_string(count + 1) + " of " + f.usage +
                                    " must depend on t and the parameters only (it is "
                                    "differentiated in time)");
              }
            }
          }
        }
        ++count;
        skipSpace();
        if (peek() != ',') break;
        ++pos_;
      }
    }
    leave();
    expectClose(open, "',' or ')'");
    if (count != f.arity) {
      fail(name_begin, "function '" + f.name + "' takes " + std::to_string(f.arity) +
                           (f.arity == 1 ? " argument" : " arguments") + ", got " +
                           std::to_string(count) + "; expected " + f.usage);
    }
    Instruction in{double(index), column, Op::kHost};
    in.count = std::uint16_t(count);
    code_.push_back(in);
  }

  void parseCall(std::string_view name, std::size_t name_begin, int column) {
    const FunctionInfo* f = findFunction(name);
    int host_index = -1;
    if (f == nullptr) {
      if (const ExpressionFunction* h = findHostFunction(name, host_index)) {
        parseHostCall(*h, host_index, name_begin, column);
        return;
      }
    }
    if (f == nullptr) {
      if (isReservedName(name) || (lookup_ && lookup_(name).has_value())) {
        fail(name_begin, "'" + std::string(name) + "' is not a function; write '" +
                             std::string(name) + "*(...)' to multiply");
      }
      std::vector<std::string> candidates;
      for (const FunctionInfo& g : kFunctions) candidates.emplace_back(g.name);
      if (symbols_) {
        for (const ExpressionFunction& g : symbols_->functions) candidates.push_back(g.name);
      }
      const std::string suggestion = closestName(name, candidates).value_or("");
      fail(name_begin,
           "unknown function '" + std::string(name) + "'" +
               (suggestion.empty() ? std::string() : " (did you mean '" + suggestion + "'?)"));
    }
    const std::size_t open = pos_;
    ++pos_;  // '('
    enter();
    std::vector<std::size_t> args;
    skipSpace();
    if (peek() != ')') {
      args.push_back(parseSum());
      skipSpace();
      while (peek() == ',') {
        ++pos_;
        // clamp(x, lo, hi): emit max(x, lo) before hi's code, so min(., hi) follows it.
        if (f->arity == 3 && args.size() == 2) emitBinary(Op::kMax, args[0], args[1], column);
        args.push_back(parseSum());
        skipSpace();
      }
    }
    leave();
    expectClose(open, "',' or ')'");
    if (static_cast<int>(args.size()) != f->arity) {
      fail(name_begin, "function '" + std::string(name) + "' takes " + std::to_string(f->arity) +
                           (f->arity == 1 ? " argument" : " arguments") + ", got " +
                           std::to_string(args.size()));
    }
    if (f->arity == 1) {
      emitUnary(f->op, args[0], 0.0, column);
    } else if (f->arity == 3) {
      emitBinary(f->op, args[0], args[2], column);
    } else {
      emitBinary(f->op, args[0], args[1], column);
    }
  }

  // Consumes the ')' matching the '(' at byte open, or throws saying what was expected.
  void expectClose(std::size_t open, std::string_view expected) {
    skipSpace();
    if (peek() == ')') {
      ++pos_;
      return;
    }
    const std::string close_note = " to close '(' at column " + std::to_string(columnAt(open));
    if (pos_ == text_.size()) {
      fail(pos_, "unexpected end of expression, expected " + std::string(expected) + close_note);
    }
    if (!isGrammarChar(text_[pos_])) failCharacter();
    fail(pos_, "expected " + std::string(expected) + close_note + ", found '" +
                   std::string(1, text_[pos_]) + "'");
  }

  [[noreturn]] void failTrailing() {
    const char c = text_[pos_];
    if (c == ')') fail(pos_, "unexpected ')' without a matching '('");
    if (c == ',') fail(pos_, "unexpected ',' outside a function's argument list");
    if (isNameChar(c) || c == '.' || c == '(') {
      fail(pos_, "unexpected '" + std::string(1, c) +
                     "' after a complete expression, expected an operator (missing '*'?)");
    }
    failCharacter();
  }

  // Throws "unexpected character" for the (possibly multi-byte UTF-8) character at pos_.
  [[noreturn]] void failCharacter() {
    std::size_t end = pos_ + 1;
    while (end < text_.size() && (static_cast<unsigned char>(text_[end]) & 0xC0) == 0x80) ++end;
    const auto byte = static_cast<unsigned char>(text_[pos_]);
    if (byte < 0x20 || byte == 0x7f) {  // a control character: named by its code, one line
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", unsigned(byte));
      fail(pos_, std::string("unexpected control character ") + code);
    }
    fail(pos_, "unexpected character '" + std::string(text_.substr(pos_, end - pos_)) + "'");
  }

  // ---- code emission with constant folding ----

  void emitConst(double value, int column) { code_.push_back({value, column, Op::kConst}); }

  bool isSingleConst(std::size_t begin, std::size_t end) const {
    return end - begin == 1 && code_[begin].op == Op::kConst;
  }

  // Replaces code_[begin, end) by the constant r.v, or throws if r is not finite.
  void foldTo(std::size_t begin, Jet r, Op op, Jet a, Jet b, double imm, int column) {
    if (!std::isfinite(r.v)) {
      failColumn(column, describeFailure(op, a, b, imm, r));
    }
    code_.resize(begin);
    code_.push_back({r.v, column, Op::kConst});
  }

  void emitUnary(Op op, std::size_t start, double imm, int column) {
    if (isSingleConst(start, code_.size())) {
      const Jet a = Jet::constant(code_[start].imm);
      foldTo(start, applyUnary(op, a, imm), op, a, {}, imm, column);
      return;
    }
    code_.push_back({imm, column, op});
  }

  void emitBinary(Op op, std::size_t left, std::size_t right, int column) {
    const bool left_const = isSingleConst(left, right);
    const bool right_const = isSingleConst(right, code_.size());
    if (op == Op::kPow && right_const) {
      // A constant exponent: integer powers work for every base, others need a base >= 0.
      const double c = code_[right].imm;
      const Op fused = (c == std::trunc(c) && std::fabs(c) <= 1e9) ? Op::kPowInt : Op::kPowC;
      code_.pop_back();
      emitUnary(fused, left, c, column);
      return;
    }
    if (left_const && right_const) {
      const Jet a = Jet::constant(code_[left].imm);
      const Jet b = Jet::constant(code_[right].imm);
      foldTo(left, applyBinary(op, a, b), op, a, b, 0.0, column);
      return;
    }
    if (right_const) {
      const double c = code_[right].imm;
      Op fused = op;
      double imm = c;
      switch (op) {
        case Op::kAdd:
          fused = Op::kAddC;
          break;
        case Op::kSub:
          fused = Op::kAddC, imm = -c;
          break;
        case Op::kMul:
          fused = Op::kMulC;
          break;
        case Op::kDiv:
          fused = Op::kDivC;
          break;
        default:
          break;
      }
      if (fused != op) {
        code_.pop_back();
        code_.push_back({imm, column, fused});
        return;
      }
    }
    if (left_const) {
      const double c = code_[left].imm;
      Op fused = op;
      switch (op) {
        case Op::kAdd:
          fused = Op::kAddC;
          break;
        case Op::kSub:
          fused = Op::kRSubC;
          break;
        case Op::kMul:
          fused = Op::kMulC;
          break;
        case Op::kDiv:
          fused = Op::kRDivC;
          break;
        default:
          break;
      }
      if (fused != op) {
        code_.erase(code_.begin() + static_cast<std::ptrdiff_t>(left));
        code_.push_back({c, column, fused});
        return;
      }
    }
    code_.push_back({0.0, column, op});
  }

  // ---- helpers ----

  void skipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r')) {
      ++pos_;
    }
  }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  int columnAt(std::size_t pos) const { return columnOf(text_, pos); }

  void enter() {
    if (++nesting_ > kMaxNesting) {
      fail(pos_,
           "expression nests too deeply (more than " + std::to_string(kMaxNesting) + " levels)");
    }
  }
  void leave() { --nesting_; }

  [[noreturn]] void fail(std::size_t pos, const std::string& detail) const {
    throw ExpressionError(detail, text_, columnAt(pos));
  }
  [[noreturn]] void failColumn(int column, const std::string& detail) const {
    throw ExpressionError(detail, text_, column);
  }

  std::string_view text_;
  const ParameterLookup& lookup_;
  const std::vector<std::string>& knownNames_;
  const ExpressionSymbols* symbols_ = nullptr;
  std::size_t pos_ = 0;
  int nesting_ = 0;
  std::vector<Instruction> code_;
  std::set<std::string, std::less<>> used_;
};

// ---------------------------------------------------------------------------------------------
// Expression

Expression::Expression() : text_("0"), code_{{0.0, 1, Op::kConst}} {}

Expression Expression::parse(std::string_view text, const ParameterMap& parameters) {
  const ParameterLookup lookup = [&parameters](std::string_view name) -> std::optional<double> {
    const auto it = parameters.find(name);
    if (it == parameters.end()) return std::nullopt;
    return it->second;
  };
  std::vector<std::string> names;
  names.reserve(parameters.size());
  for (const auto& [name, value] : parameters) names.push_back(name);
  return ExpressionParser(text, lookup, names).parse();
}

Expression Expression::parseWith(std::string_view text, const ParameterLookup& lookup,
                                 const std::vector<std::string>& knownNames) {
  return ExpressionParser(text, lookup, knownNames).parse();
}

Expression Expression::parseWith(std::string_view text, const ParameterLookup& lookup,
                                 const std::vector<std::string>& knownNames,
                                 const ExpressionSymbols& symbols) {
  return ExpressionParser(text, lookup, knownNames, &symbols).parse();
}

template <bool kChecked>
Jet Expression::run(double t, ExpressionHost* host) const {
  // The top of the stack lives in acc, the values below it in uninitialised storage (every slot
  // is written before it is read). The first leaf pushes the empty acc, so the storage holds at
  // most maxStack_ <= kMaxStack slots.
  union Stack {
    Stack() {}
    Jet slot[kMaxStack + 1];  // + 1: a host call stores the top after its arguments
  } stack;
  Jet* s = stack.slot;
  int top = -1;
  Jet acc;
  for (const Instruction& in : code_) {
    const Op op = in.op;
    if (op == Op::kConst) {
      s[++top] = acc;
      acc = Jet::constant(in.imm);
    } else if (op == Op::kTime) {
      s[++top] = acc;
      acc = Jet::variable(t);
    } else if (op == Op::kVar) {
      s[++top] = acc;
      acc = host ? host->variable(int(in.imm)) : Jet{kNaN, kNaN, kNaN};
    } else if (op == Op::kHost) {
      // The arguments in order: the count - 1 values below the top, then the top.
      const int count = int(in.count);
      s[top + 1] = acc;
      const Jet* args = s + top + 2 - count;
      acc = host ? host->call(int(in.imm), args, count) : Jet{kNaN, kNaN, kNaN};
      top -= count - 1;
      if constexpr (kChecked) {
        if (!std::isfinite(acc.v)) {
          throw ExpressionError(
              "at t = " + formatNumber(t) + ": a non-finite value (" + formatNumber(acc.v) + ")",
              text_, in.column);
        }
      }
    } else if (isBinary(op)) {
      const Jet a = s[top--];
      const Jet b = acc;
      acc = applyBinary(op, a, b);
      if constexpr (kChecked) {
        if (!isFinite(acc)) {
          throw ExpressionError(
              "at t = " + formatNumber(t) + ": " + describeFailure(op, a, b, in.imm, acc), text_,
              in.column);
        }
      }
    } else {
      const Jet a = acc;
      acc = applyUnary(op, a, in.imm);
      if constexpr (kChecked) {
        if (!isFinite(acc)) {
          throw ExpressionError(
              "at t = " + formatNumber(t) + ": " + describeFailure(op, a, {}, in.imm, acc), text_,
              in.column);
        }
      }
    }
  }
  assert(top == 0 && "program must leave exactly one value");
  return acc;
}

Jet Expression::evaluate(double t) const {
  return run<false>(t, nullptr);
}

Jet Expression::evaluate(double t, ExpressionHost& host) const {
  return run<false>(t, &host);
}

Jet Expression::evaluateChecked(double t, ExpressionHost& host) const {
  if (!std::isfinite(t)) {
    throw ExpressionError("time t = " + formatNumber(t) + " is not finite", text_, 1);
  }
  return run<true>(t, &host);
}

Jet Expression::evaluateChecked(double t) const {
  if (!std::isfinite(t)) {
    throw ExpressionError("time t = " + formatNumber(t) + " is not finite", text_, 1);
  }
  return run<true>(t, nullptr);
}

}  // namespace kinviz
