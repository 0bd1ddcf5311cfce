#pragma once
// What the parts of the expression implementation share (not for users: include
// expression.hpp): the opcodes of a compiled program, the language's limits and constants, the
// table of built-in functions, the pieces of error messages, and the opcodes applied to Jets for
// constant folding.
//
//   expression            ExpressionError, Expression's construction and parse entry points
//   expression_scanner    characters, numbers and names of the text
//   expression_parser     recursive descent over the grammar, emitting postfix code
//   expression_emitter    postfix code with constant folding as it is emitted
//   expression_evaluator  what each opcode does to a Jet, and the stack machine running a
//                         program (Expression::evaluate, evaluateChecked)
//   expression_functions  the built-in functions and reserved names
//   expression_messages   numbers, columns and failed operations as messages say them

#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <string_view>

#include "kinematics/motion/expression.hpp"
#include "kinematics/motion/jet.hpp"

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

namespace expression_detail {

using Op = Expression::Op;
using Instruction = Expression::Instruction;

constexpr int kMaxStack = 64;     // evaluation stack slots (on the C++ stack, no allocation)
constexpr int kMaxNesting = 200;  // parser recursion depth
constexpr std::size_t kMaxInstructions = 10'000;      // operations of one compiled expression
constexpr double kDegree = std::numbers::pi / 180.0;  // the unit deg, in rad
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// True for the opcodes that push one value (constant, time, state variable).
inline bool isLeaf(Op op) {
  return op == Op::kConst || op == Op::kTime || op == Op::kVar;
}
/// True for the opcodes that pop b and replace a by a (op) b.
inline bool isBinary(Op op) {
  return op >= Op::kAdd;
}

// ---------------------------------------------------------------------------------------------
// Built-in functions (expression_functions.cpp)

/// A built-in function: its name, opcode and number of arguments.
struct FunctionInfo {
  std::string_view name;
  Op op;
  int arity;
};

/// The built-in functions, in the order "did you mean" considers them.
std::span<const FunctionInfo> builtinFunctions();
/// The built-in function called `name`, or nullptr.
const FunctionInfo* findFunction(std::string_view name);
/// True for t, pi, e and deg, which no parameter may shadow.
bool isReservedName(std::string_view name);
/// The operation of `op` as messages name it ("'+'", "power", "sqrt"); "?" when it has none.
std::string_view opName(Op op);

// ---------------------------------------------------------------------------------------------
// Messages (expression_messages.cpp)

/// x as std::to_chars writes it: the shortest text that reads back as x ("0.5", "inf").
std::string formatNumber(double x);
/// 1-based column in characters (UTF-8 code points) of byte offset pos in text.
int columnOf(std::string_view text, std::size_t pos);
/// Why an operation produced a non-finite result r from finite operands a, b (imm: immediate).
std::string describeFailure(Op op, Jet a, Jet b, double imm, Jet r);

// ---------------------------------------------------------------------------------------------
// Opcodes on Jets (expression_evaluator.cpp), for folding constants at parse time

/// One unary instruction applied to a (imm is the instruction's immediate).
Jet applyUnaryOp(Op op, Jet a, double imm);
/// One binary instruction applied to a (op) b.
Jet applyBinaryOp(Op op, Jet a, Jet b);

}  // namespace expression_detail
}  // namespace kinviz
