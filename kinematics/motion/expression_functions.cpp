// The built-in functions of the expression language, its reserved names, and the names of the
// operations as messages give them.
#include <array>

#include "kinematics/motion/expression_internal.hpp"

namespace kinviz::expression_detail {

namespace {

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

}  // namespace

std::span<const FunctionInfo> builtinFunctions() {
  return kFunctions;
}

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

}  // namespace kinviz::expression_detail
