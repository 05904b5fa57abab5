#include "core/scene_expression.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>

namespace attache {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxNesting = 64;  ///< parentheses and parameter chains; deeper is a mistake

struct Function {
  int arity;
  double (*apply)(const double*);
};

const std::map<std::string, double>& constants() {
  static const std::map<std::string, double> c{{"pi", kPi}, {"deg", kPi / 180.0}};
  return c;
}

const std::map<std::string, Function>& functions() {
  static const std::map<std::string, Function> f{
      {"sqrt", {1, [](const double* a) { return std::sqrt(a[0]); }}},
      {"abs", {1, [](const double* a) { return std::abs(a[0]); }}},
      {"sin", {1, [](const double* a) { return std::sin(a[0]); }}},
      {"cos", {1, [](const double* a) { return std::cos(a[0]); }}},
      {"tan", {1, [](const double* a) { return std::tan(a[0]); }}},
      {"asin", {1, [](const double* a) { return std::asin(a[0]); }}},
      {"acos", {1, [](const double* a) { return std::acos(a[0]); }}},
      {"atan", {1, [](const double* a) { return std::atan(a[0]); }}},
      {"atan2", {2, [](const double* a) { return std::atan2(a[0], a[1]); }}},
      {"hypot", {2, [](const double* a) { return std::hypot(a[0], a[1]); }}},
      {"min", {2, [](const double* a) { return std::min(a[0], a[1]); }}},
      {"max", {2, [](const double* a) { return std::max(a[0], a[1]); }}},
      {"floor", {1, [](const double* a) { return std::floor(a[0]); }}},
      {"ceil", {1, [](const double* a) { return std::ceil(a[0]); }}},
      {"round", {1, [](const double* a) { return std::round(a[0]); }}},
  };
  return f;
}

/// Recursive-descent evaluator over one expression string. Names resolve through `lookup`.
class Parser {
 public:
  Parser(const std::string& text, const SourceLocation& where,
         std::function<double(const std::string&)> lookup)
      : s_(text), where_(where), lookup_(std::move(lookup)) {}

  double run() {
    skip();
    if (pos_ == s_.size()) error("empty expression");
    const double v = expr(0);
    skip();
    if (pos_ != s_.size()) error("unexpected " + describe_here());
    return v;
  }

 private:
  [[noreturn]] void error(const std::string& msg) const {
    throw ExpressionError(where_, msg + " in expression '" + s_ + "'");
  }

  std::string describe_here() const {
    return pos_ < s_.size() ? "'" + std::string(1, s_[pos_]) + "' at character " +
                                  std::to_string(pos_ + 1)
                            : "end";
  }

  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }

  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  double expr(int depth) {
    if (depth > kMaxNesting) error("expression nested too deeply");
    double v = term(depth);
    for (;;) {
      if (eat('+'))
        v += term(depth);
      else if (eat('-'))
        v -= term(depth);
      else
        return v;
    }
  }

  double term(int depth) {
    double v = unary(depth);
    for (;;) {
      if (eat('*')) {
        v *= unary(depth);
      } else if (eat('/')) {
        const double d = unary(depth);
        if (d == 0) error("division by zero");
        v /= d;
      } else {
        return v;
      }
    }
  }

  double unary(int depth) {
    if (eat('-')) return -unary(depth + 1);
    if (eat('+')) return unary(depth + 1);
    const double base = primary(depth);
    if (eat('^')) return std::pow(base, unary(depth + 1));
    return base;
  }

  double primary(int depth) {
    skip();
    if (pos_ == s_.size()) error("expected a number, a name or '(' but the expression ends");
    const char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      const double v = expr(depth + 1);
      if (!eat(')')) error("expected ')' but found " + describe_here());
      return v;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c))) return name(depth);
    error("expected a number, a name or '(' but found " + describe_here());
  }

  double number() {
    const std::size_t start = pos_;
    auto digits = [&] {
      std::size_t n = 0;
      while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_, ++n;
      return n;
    };
    std::size_t n = digits();
    if (pos_ < s_.size() && s_[pos_] == '.') {
      ++pos_;
      n += digits();
    }
    if (n == 0) error("malformed number at character " + std::to_string(start + 1));
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
      if (digits() == 0) error("malformed exponent at character " + std::to_string(start + 1));
    }
    return std::stod(s_.substr(start, pos_ - start));
  }

  double name(int depth) {
    const std::size_t start = pos_;
    while (pos_ < s_.size() &&
           (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
      ++pos_;
    const std::string id = s_.substr(start, pos_ - start);
    skip();
    if (pos_ < s_.size() && s_[pos_] == '(') {
      auto f = functions().find(id);
      if (f == functions().end()) error("unknown function '" + id + "'");
      ++pos_;
      double args[2] = {0, 0};
      for (int i = 0; i < f->second.arity; ++i) {
        if (i > 0 && !eat(',')) error("function '" + id + "' takes " +
                                      std::to_string(f->second.arity) + " arguments");
        args[i] = expr(depth + 1);
      }
      if (!eat(')')) error("expected ')' after the arguments of '" + id + "'");
      return f->second.apply(args);
    }
    if (auto c = constants().find(id); c != constants().end()) return c->second;
    if (functions().count(id)) error("function '" + id + "' needs arguments in parentheses");
    return lookup_(id);
  }

  const std::string& s_;
  const SourceLocation& where_;
  std::function<double(const std::string&)> lookup_;
  std::size_t pos_ = 0;
};

}  // namespace

bool is_expression_identifier(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

bool is_expression_builtin(const std::string& name) {
  return constants().count(name) != 0 || functions().count(name) != 0;
}

void ExpressionTable::define(const std::string& name, const std::string& expression,
                             SourceLocation where) {
  Param& p = params_[name];
  p.expression = expression;
  p.where = std::move(where);
  p.state = State::Pending;
}

double ExpressionTable::evaluate(const std::string& expression, const SourceLocation& where) {
  const double v =
      Parser(expression, where, [&](const std::string& id) { return parameter(id, where); }).run();
  if (!std::isfinite(v))
    throw ExpressionError(where, "expression '" + expression + "' is not a finite number");
  return v;
}

double ExpressionTable::parameter(const std::string& name, const SourceLocation& used_at) {
  auto it = params_.find(name);
  if (it == params_.end()) throw ExpressionError(used_at, "unknown parameter '" + name + "'");
  Param& p = it->second;
  if (p.state == State::Done) return p.value;
  if (p.state == State::Evaluating || evaluating_.size() > static_cast<std::size_t>(kMaxNesting)) {
    std::string chain;
    auto from = std::find(evaluating_.begin(), evaluating_.end(), name);
    for (auto i = from; i != evaluating_.end(); ++i) chain += *i + " -> ";
    throw ExpressionError(p.where, "parameter '" + name + "' depends on itself (" + chain + name +
                                       ")");
  }
  p.state = State::Evaluating;
  evaluating_.push_back(name);
  const double v = evaluate(p.expression, p.where);
  evaluating_.pop_back();
  p.value = v;
  p.state = State::Done;
  return v;
}

void ExpressionTable::evaluate_all() {
  for (auto& [name, p] : params_)
    if (p.state != State::Done) parameter(name, p.where);
}

}  // namespace attache
