// The pieces of expression messages: numbers and columns as they are written, and why an
// operation failed.
#include <array>
#include <charconv>
#include <cmath>

#include "kinematics/motion/expression_internal.hpp"

namespace kinviz::expression_detail {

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

}  // namespace kinviz::expression_detail
