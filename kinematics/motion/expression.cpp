#include "kinematics/motion/expression.hpp"

#include <utility>

#include "kinematics/motion/expression_internal.hpp"
#include "kinematics/motion/expression_parser.hpp"

namespace kinviz {

using expression_detail::Op;

// ---------------------------------------------------------------------------------------------
// ExpressionError

ExpressionError::ExpressionError(std::string detail, std::string_view text, int column)
    : std::runtime_error("column " + std::to_string(column) + ": " + detail + " in '" +
                         std::string(text) + "'"),
      detail_(std::move(detail)),
      text_(text),
      column_(column) {}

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

}  // namespace kinviz
