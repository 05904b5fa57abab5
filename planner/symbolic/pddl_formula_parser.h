#pragma once
// Internal to the PDDL parser: turns condition/effect/expression s-expressions into the lifted
// AST with every name resolved and type-checked. Used by pddl_parser.cpp (domain) and
// pddl_problem_parser.cpp (problem); not part of the public API.

#include <map>
#include <string>
#include <vector>

#include "planner/symbolic/pddl_ast.h"
#include "planner/symbolic/pddl_lexer.h"

namespace attache::symbolic::detail {

/// Variables visible at a point of a formula. Innermost binding wins (quantifiers may shadow).
class Scope {
 public:
  struct Var {
    std::string name;
    std::vector<int> types;
    int slot;
  };
  /// Binds `v` to a new slot and returns the slot.
  int push(const TypedName& v);
  void pop(std::size_t n);
  const Var* find(const std::string& name) const;
  std::size_t size() const { return vars_.size(); }
  int num_slots() const { return next_slot_; }
  /// "?x, ?y" — the visible variables, for "undefined variable" messages.
  std::string names() const;

 private:
  std::vector<Var> vars_;
  int next_slot_ = 0;
};

/// Where a formula appears; decides what is legal in it.
struct FormulaContext {
  bool durative = false;  ///< ?duration allowed in expressions
  bool metric = false;    ///< (total-time) allowed
  std::string owner;      ///< "action pick-up", "goal", ... for messages
};

/// Parses formulas against a fully declared domain (types, constants, predicates, functions,
/// modules) and, for problem formulas, the problem's objects. Stateless apart from the warnings
/// sink; every method throws ParseError at the offending token.
class FormulaParser {
 public:
  /// `problem` is null while parsing the domain: objects are then the domain's constants only.
  FormulaParser(const Domain& domain, const Problem* problem, std::vector<Warning>& warnings);

  // ---- typed lists -------------------------------------------------------------------------
  /// `?a ?b - t ?c - (either u v) ?d` (variables) or `a b - t` (objects). Unknown type names are
  /// errors unless `undeclared_type_is_object`, which accepts them as `object` with a warning.
  /// Repeated names are errors unless `allow_repeats` (predicate/function declarations, whose
  /// parameter names are mere documentation: IPC's logistics declares `(in ?obj ?obj)`).
  std::vector<TypedName> typed_list(const std::vector<SExpr>& items, std::size_t begin,
                                    std::size_t end, bool variables,
                                    bool undeclared_type_is_object = false,
                                    bool allow_repeats = false);
  /// Resolves a type name or `(either ...)` to type indices.
  std::vector<int> type_ref(const SExpr& e, bool undeclared_type_is_object);

  // ---- formulas ----------------------------------------------------------------------------
  Condition condition(const SExpr& e, Scope& scope, const FormulaContext& ctx);
  Effect effect(const SExpr& e, Scope& scope, const FormulaContext& ctx);
  NumericExpr expression(const SExpr& e, Scope& scope, const FormulaContext& ctx);
  /// Conditions of a durative action, split per time specifier.
  std::vector<TimedCondition> timed_conditions(const SExpr& e, Scope& scope,
                                               const FormulaContext& ctx);
  std::vector<TimedEffect> timed_effects(const SExpr& e, Scope& scope, const FormulaContext& ctx);

  // ---- pieces ------------------------------------------------------------------------------
  Term term(const SExpr& e, const Scope& scope);
  /// `(f a1 ... an)` for a declared function, arity and types checked.
  FluentTerm fluent_term(const SExpr& e, const Scope& scope);
  /// `(p a1 ... an)` for a declared predicate.
  Atom atom(const SExpr& e, const Scope& scope);
  /// `[m a1 ... an]` (or `([m ...])`); `allowed` lists the acceptable kinds.
  ModuleCall module_call(const SExpr& e, const Scope& scope, const std::vector<ModuleKind>& allowed,
                         const char* role);
  /// Checks `args` against `params` (arity and types). `what` names the callee in messages:
  /// "predicate 'at'", "function 'road-length'", "module 'checkTransit'".
  void check_arguments(const std::vector<Term>& args, const std::vector<TypedName>& params,
                       const std::string& what, const SourceLocation& call_site,
                       const Scope& scope);

  /// Quantifier variables `(?x - t ...)`: binds them in `scope`, returns them and their slots.
  void bind_variables(const SExpr& list, Scope& scope, std::vector<TypedName>& vars,
                      std::vector<int>& slots);

  /// "a location", "an object", "(either truck plane)".
  std::string type_phrase(const std::vector<int>& types) const;

  static bool is_number(const SExpr& e, double* value = nullptr);

 private:
  /// Types of an object/constant term, for type checks.
  const std::vector<int>& object_types(int object) const;
  int find_object(const std::string& name) const;
  bool is_module_form(const SExpr& e) const;
  const SExpr& module_bracket(const SExpr& e) const;
  /// `(at start X)` / `(at end X)` / `(over all X)` → its TimeSpec, else None.
  static TimeSpec time_spec_of(const SExpr& e);
  void collect_timed_conditions(const SExpr& e, Scope& scope, const FormulaContext& ctx,
                                std::vector<Condition>& wrappers,
                                std::map<TimeSpec, Condition>& out);
  void collect_timed_effects(const SExpr& e, Scope& scope, const FormulaContext& ctx,
                             std::vector<Effect>& wrappers, std::map<TimeSpec, Effect>& out);

  const Domain& domain_;
  const Problem* problem_;
  std::vector<Warning>& warnings_;
};

/// Throws ParseError "expected N elements in ..." when `e` is not a list of exactly `n` items.
void expect_list_size(const SExpr& e, std::size_t n, const std::string& form);
/// Throws unless `e` is a symbol; returns its lower-case text.
const std::string& expect_symbol(const SExpr& e, const std::string& what);

}  // namespace attache::symbolic::detail
