#include "kinematics/motion/expression_parser.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <optional>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/motion/expression_internal.hpp"

namespace kinviz {

using namespace expression_detail;

namespace {

// A name for a message: itself up to 60 bytes, else its first 57 and "..." (a name may be as
// long as the whole expression; a message stays one short line).
std::string nameExcerpt(std::string_view name) {
  return name.size() <= 60 ? std::string(name) : std::string(name.substr(0, 57)) + "...";
}

}  // namespace

ExpressionParser::ExpressionParser(std::string_view text, const ParameterLookup& lookup,
                                   const std::vector<std::string>& known_names,
                                   const ExpressionSymbols* symbols)
    : ExpressionScanner(text),
      lookup_(lookup),
      knownNames_(known_names),
      symbols_(symbols),
      code_(text) {}

Expression ExpressionParser::parse() {
  skipSpace();
  if (pos_ == text_.size()) fail(pos_, "empty expression, expected a number, name or '('");
  parseSum();
  skipSpace();
  if (pos_ != text_.size()) failTrailing();

  Expression e;
  e.text_ = std::string(text_);
  e.code_ = code_.take();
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
  // Every evaluation runs the whole program: a flat sum of a million terms would cost
  // milliseconds per instant, seconds over a check (docs/limits.md).
  if (e.code_.size() > kMaxInstructions) {
    fail(0, "expression too long: " + std::to_string(e.code_.size()) +
                " operations after folding constants, at most " + std::to_string(kMaxInstructions) +
                " are supported (see docs/limits.md)");
  }
  if (max_depth > kMaxStack) {
    fail(0, "expression too complex: it needs " + std::to_string(max_depth) +
                " evaluation stack slots, at most " + std::to_string(kMaxStack) + " are supported");
  }
  e.maxStack_ = max_depth;
  return e;
}

std::size_t ExpressionParser::parseSum() {
  const std::size_t start = parseProduct();
  for (;;) {
    skipSpace();
    const char c = peek();
    if (c != '+' && c != '-') return start;
    const int column = columnAt(pos_);
    ++pos_;
    const std::size_t right = parseProduct();
    code_.emitBinary(c == '+' ? Op::kAdd : Op::kSub, start, right, column);
  }
}

std::size_t ExpressionParser::parseProduct() {
  const std::size_t start = parseSigned();
  for (;;) {
    skipSpace();
    const char c = peek();
    if (c != '*' && c != '/') return start;
    const int column = columnAt(pos_);
    ++pos_;
    const std::size_t right = parseSigned();
    code_.emitBinary(c == '*' ? Op::kMul : Op::kDiv, start, right, column);
  }
}

std::size_t ExpressionParser::parseSigned() {
  skipSpace();
  const char c = peek();
  if (c != '-' && c != '+') return parsePower();
  const int column = columnAt(pos_);
  ++pos_;
  enter();
  const std::size_t start = parseSigned();
  leave();
  if (c == '-') code_.emitUnary(Op::kNeg, start, 0.0, column);
  return start;
}

std::size_t ExpressionParser::parsePower() {
  const std::size_t start = parsePrimary();
  skipSpace();
  if (unitLength() != 0) failMisplacedUnit();
  if (peek() != '^') return start;
  const int column = columnAt(pos_);
  ++pos_;
  enter();
  const std::size_t right = parseSigned();
  leave();
  code_.emitBinary(Op::kPow, start, right, column);
  return start;
}

std::size_t ExpressionParser::parsePrimary() {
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

// A number, and the unit deg or ° written after it: the number times pi/180, folded into one
// constant (at the unit's column).
void ExpressionParser::parseNumber() {
  const std::size_t begin = pos_;
  const std::size_t start = code_.size();
  const double value = scanNumber();
  code_.emitConst(value, columnAt(begin));
  skipSpace();
  const std::size_t length = unitLength();
  if (length == 0) return;
  const int column = columnAt(pos_);
  pos_ += length;
  code_.emitConst(kDegree, column);
  code_.emitBinary(Op::kMul, start, start + 1, column);
}

// A unit after a name, a call or a parenthesis: it converts only the number written before it.
void ExpressionParser::failMisplacedUnit() const {
  const std::string unit(text_.substr(pos_, unitLength()));
  fail(pos_, "'" + unit + "' must follow a number (as in 30" + (unit == "deg" ? " " : "") + unit +
                 "); write (EXPR)*deg to convert an expression");
}

void ExpressionParser::parseName() {
  const std::size_t begin = pos_;
  const std::string_view name = scanName(symbols_ != nullptr);
  const int column = columnAt(begin);
  skipSpace();
  if (peek() == '(') {
    parseCall(name, begin, column);
    return;
  }
  if (isReservedName(name)) {
    if (lookup_ && lookup_(name).has_value()) {
      fail(begin, "'" + std::string(name) +
                      "' is reserved (t is time, pi, e and deg are constants) but is also a scene "
                      "parameter; rename the parameter");
    }
    if (name == "t") {
      code_.push({0.0, column, Op::kTime});
    } else {
      code_.emitConst(name == "pi"  ? std::numbers::pi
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
      code_.push({double(*slot), column, Op::kVar});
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
      code_.emitConst(*value, column);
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
    fail(begin, "unknown name '" + nameExcerpt(name) + "' (did you mean '" + suggestion + "'?)");
  }
  fail(begin, "unknown name '" + nameExcerpt(name) + "', expected t, pi, e, a scene parameter" +
                  (symbols_ ? ", " + symbols_->variableKinds : std::string()) +
                  " or a function call");
}

const ExpressionFunction* ExpressionParser::findHostFunction(std::string_view name,
                                                             int& index) const {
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
void ExpressionParser::parseHostCall(const ExpressionFunction& f, int index, std::size_t name_begin,
                                     int column) {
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
        const std::string_view arg = scanName(symbols_ != nullptr);
        const std::optional<int> k = symbols_->name ? symbols_->name(arg) : std::nullopt;
        if (!k) {
          fail(arg_begin, "'" + std::string(arg) + "' is not a " + symbols_->nameKind +
                              " (argument " + std::to_string(count + 1) + " of " + f.usage + ")" +
                              didYouMean(arg, symbols_->nameCandidates));
        }
        code_.emitConst(double(*k), columnAt(arg_begin));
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
  code_.push(in);
}

void ExpressionParser::parseCall(std::string_view name, std::size_t name_begin, int column) {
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
      fail(name_begin, "'" + nameExcerpt(name) + "' is not a function; write '" +
                           nameExcerpt(name) + "*(...)' to multiply");
    }
    std::vector<std::string> candidates;
    for (const FunctionInfo& g : builtinFunctions()) candidates.emplace_back(g.name);
    if (symbols_) {
      for (const ExpressionFunction& g : symbols_->functions) candidates.push_back(g.name);
    }
    const std::string suggestion = closestName(name, candidates).value_or("");
    fail(name_begin,
         "unknown function '" + nameExcerpt(name) + "'" +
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
      if (f->arity == 3 && args.size() == 2) code_.emitBinary(Op::kMax, args[0], args[1], column);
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
    code_.emitUnary(f->op, args[0], 0.0, column);
  } else if (f->arity == 3) {
    code_.emitBinary(f->op, args[0], args[2], column);
  } else {
    code_.emitBinary(f->op, args[0], args[1], column);
  }
}

// Consumes the ')' matching the '(' at byte open, or throws saying what was expected.
void ExpressionParser::expectClose(std::size_t open, std::string_view expected) {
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

void ExpressionParser::failTrailing() {
  const char c = text_[pos_];
  if (c == ')') fail(pos_, "unexpected ')' without a matching '('");
  if (c == ',') fail(pos_, "unexpected ',' outside a function's argument list");
  if (isNameChar(c) || c == '.' || c == '(') {
    fail(pos_, "unexpected '" + std::string(1, c) +
                   "' after a complete expression, expected an operator (missing '*'?)");
  }
  failCharacter();
}

void ExpressionParser::enter() {
  if (++nesting_ > kMaxNesting) {
    fail(pos_,
         "expression nests too deeply (more than " + std::to_string(kMaxNesting) + " levels)");
  }
}

}  // namespace kinviz
