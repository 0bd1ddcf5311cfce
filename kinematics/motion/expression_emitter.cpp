#include "kinematics/motion/expression_emitter.hpp"

#include <cmath>
#include <cstddef>

#include "kinematics/motion/expression.hpp"

namespace kinviz::expression_detail {

void ExpressionEmitter::emitConst(double value, int column) {
  code_.push_back({value, column, Op::kConst});
}

bool ExpressionEmitter::isSingleConst(std::size_t begin, std::size_t end) const {
  return end - begin == 1 && code_[begin].op == Op::kConst;
}

// Replaces code_[begin, end) by the constant r.v, or throws if r is not finite.
void ExpressionEmitter::foldTo(std::size_t begin, Jet r, Op op, Jet a, Jet b, double imm,
                               int column) {
  if (!std::isfinite(r.v)) {
    throw ExpressionError(describeFailure(op, a, b, imm, r), text_, column);
  }
  code_.resize(begin);
  code_.push_back({r.v, column, Op::kConst});
}

void ExpressionEmitter::emitUnary(Op op, std::size_t start, double imm, int column) {
  if (isSingleConst(start, code_.size())) {
    const Jet a = Jet::constant(code_[start].imm);
    foldTo(start, applyUnaryOp(op, a, imm), op, a, {}, imm, column);
    return;
  }
  code_.push_back({imm, column, op});
}

void ExpressionEmitter::emitBinary(Op op, std::size_t left, std::size_t right, int column) {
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
    foldTo(left, applyBinaryOp(op, a, b), op, a, b, 0.0, column);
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

}  // namespace kinviz::expression_detail
