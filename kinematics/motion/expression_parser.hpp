#pragma once
// The parser of expressions: recursive descent over the grammar of expression.hpp, emitting
// postfix code with constant folding as it goes (expression_emitter.hpp), then measuring the
// program's stack.

#include <cstddef>
#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "kinematics/motion/expression.hpp"
#include "kinematics/motion/expression_emitter.hpp"
#include "kinematics/motion/expression_scanner.hpp"

namespace kinviz {

/// Parses one expression text into an Expression; lookup, known_names and symbols must outlive
/// the parser.
class ExpressionParser : private expression_detail::ExpressionScanner {
 public:
  /// A parser of `text` with the parameters of `lookup`, the names of `known_names` for "did
  /// you mean", and (for an expression of a state) the variables and functions of `symbols`.
  ExpressionParser(std::string_view text, const ParameterLookup& lookup,
                   const std::vector<std::string>& known_names,
                   const ExpressionSymbols* symbols = nullptr);

  /// The compiled expression; throws ExpressionError on any syntax or name error.
  Expression parse();

 private:
  // Every parse function emits the code of one sub-expression at the end of code_ and returns
  // the index where it starts.
  std::size_t parseSum();
  std::size_t parseProduct();
  std::size_t parseSigned();
  std::size_t parsePower();
  std::size_t parsePrimary();
  void parseNumber();
  void parseName();
  const ExpressionFunction* findHostFunction(std::string_view name, int& index) const;
  void parseHostCall(const ExpressionFunction& f, int index, std::size_t name_begin, int column);
  void parseCall(std::string_view name, std::size_t name_begin, int column);
  void expectClose(std::size_t open, std::string_view expected);
  [[noreturn]] void failMisplacedUnit() const;
  [[noreturn]] void failTrailing();

  void enter();
  void leave() { --nesting_; }

  const ParameterLookup& lookup_;
  const std::vector<std::string>& knownNames_;
  const ExpressionSymbols* symbols_ = nullptr;
  int nesting_ = 0;
  expression_detail::ExpressionEmitter code_;
  std::set<std::string, std::less<>> used_;
};

}  // namespace kinviz
