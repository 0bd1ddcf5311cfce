// What each opcode does to a Jet, and the stack machine that runs a compiled program. The
// opcodes and the machine share this file so that the machine's loop inlines every opcode.
#include <cassert>
#include <cmath>

#include "kinematics/motion/expression.hpp"
#include "kinematics/motion/expression_internal.hpp"

namespace kinviz {

namespace expression_detail {

namespace {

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

}  // namespace

Jet applyUnaryOp(Op op, Jet a, double imm) {
  return applyUnary(op, a, imm);
}

Jet applyBinaryOp(Op op, Jet a, Jet b) {
  return applyBinary(op, a, b);
}

}  // namespace expression_detail

using namespace expression_detail;

// ---------------------------------------------------------------------------------------------
// The stack machine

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
