#pragma once
// Arithmetic over named parameters, so every dimension in a scene file can be a named value:
//   parameters: {table_height: 0.72, leg: table_height - 0.03}
//   pose: {xyz: [0.5 + table_depth / 2, 0, table_height]}
// Grammar: numbers, parameter names, + - * / ^ (right-associative), parentheses, unary minus,
// constants pi and deg (= pi/180, so `90*deg` reads as degrees) and the functions
// sqrt abs sin cos tan asin acos atan atan2 hypot min max floor ceil round.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"

namespace attache {

/// A malformed expression, an unknown name, a cycle among parameters or a non-finite result.
/// where() is the location of the expression in which it happened.
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(SourceLocation where, const std::string& message)
      : std::runtime_error(message), where_(std::move(where)) {}
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

/// Letters, digits and '_', starting with a letter.
bool is_expression_identifier(const std::string& name);
/// True for the built-in constants and functions (names parameters must not take).
bool is_expression_builtin(const std::string& name);

/// Named parameters, each defined by an expression that may use the others; evaluated lazily
/// (definition order does not matter, cycles are reported). Not thread-safe: one per load.
class ExpressionTable {
 public:
  /// Defines or redefines `name` (a later definition replaces an earlier one, which is how a
  /// derived scene overrides its base). `where` locates the definition for messages.
  void define(const std::string& name, const std::string& expression, SourceLocation where);
  bool defined(const std::string& name) const { return params_.count(name) != 0; }

  /// Value of `expression`; `where` locates it for messages. Throws ExpressionError.
  double evaluate(const std::string& expression, const SourceLocation& where);
  /// Evaluates every parameter (so broken unused ones are reported too). Throws ExpressionError.
  void evaluate_all();

 private:
  enum class State { Pending, Evaluating, Done };
  struct Param {
    std::string expression;
    SourceLocation where;
    State state = State::Pending;
    double value = 0;
  };
  double parameter(const std::string& name, const SourceLocation& used_at);

  std::map<std::string, Param> params_;
  std::vector<std::string> evaluating_;  // stack of parameters being evaluated, for cycle messages
};

}  // namespace attache
