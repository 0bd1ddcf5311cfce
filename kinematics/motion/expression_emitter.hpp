#pragma once
// The postfix code of an expression as the parser emits it, sub-expression after
// sub-expression, with constant folding as it goes: an operation on constants becomes one
// constant, and an operation with one constant operand becomes one instruction with an
// immediate (x + 2 -> kAddC 2, t^2 -> kPowInt 2).

#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

#include "kinematics/motion/expression_internal.hpp"
#include "kinematics/motion/jet.hpp"

namespace kinviz::expression_detail {

/// Code being emitted for the expression `text` (which must outlive the emitter).
class ExpressionEmitter {
 public:
  /// No code yet; fold errors name `text`.
  explicit ExpressionEmitter(std::string_view text) : text_(text) {}

  /// Number of instructions so far: the index where the next sub-expression's code starts.
  std::size_t size() const { return code_.size(); }
  /// Instruction i, i < size().
  const Instruction& operator[](std::size_t i) const { return code_[i]; }
  /// Appends `in` as it is (time, a state variable, a host call).
  void push(const Instruction& in) { code_.push_back(in); }

  /// Appends the constant `value`.
  void emitConst(double value, int column);
  /// Applies the unary `op` (immediate imm) to the code from `start` to the end, folding it
  /// when that code is one constant; throws ExpressionError when the folded value is not finite.
  void emitUnary(Op op, std::size_t start, double imm, int column);
  /// Applies the binary `op` to the code [left, right) and [right, end), folding constants;
  /// throws ExpressionError when a folded value is not finite.
  void emitBinary(Op op, std::size_t left, std::size_t right, int column);

  /// The code emitted, moved out of the emitter.
  std::vector<Instruction> take() { return std::move(code_); }

 private:
  bool isSingleConst(std::size_t begin, std::size_t end) const;
  void foldTo(std::size_t begin, Jet r, Op op, Jet a, Jet b, double imm, int column);

  std::string_view text_;
  std::vector<Instruction> code_;
};

}  // namespace kinviz::expression_detail
