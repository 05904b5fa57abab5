#pragma once
// The lifted (ungrounded) representation of a PDDL 2.1 + PDDL/M domain and problem, as produced by
// the parser (planner/symbolic/pddl_parser.h) after its semantic checks.
//
// Conventions every consumer may rely on once a Domain/Problem came out of the parser:
//  * Names are lower-case (PDDL is case-insensitive), EXCEPT ModuleDecl::function/library and
//    ModuleOption::function/library/args, which stay exactly as written (they name C symbols and
//    files). Variables keep their leading '?'.
//  * Every reference is resolved: Atom::predicate, FluentTerm::function and ModuleCall::module hold
//    indices into the Domain's tables; Term::slot / Term::object are set (see Term). Arity and
//    argument types have been checked against the declarations.
//  * Durative actions: every time specifier has been pulled out of the condition/effect trees into
//    TimedCondition/TimedEffect, so a Condition or Effect tree below a time specifier never
//    contains another one. Plain (instantaneous) actions use TimeSpec::None.
//  * Every node carries the SourceLocation of its first token (file:line:column) for diagnostics.
//  * The type `object` always exists as Domain::types[0]; every other type has a parent chain that
//    ends in it.
//
// This header is plain data: no geometry, no search, no modules loaded. Safe to copy; not shared
// between threads while being mutated.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"

namespace attache::symbolic {

using attache::SourceLocation;

/// Index of the root type `object` in Domain::types.
constexpr int kObjectType = 0;

/// A non-fatal finding (accepted TFD/M quirk, unused declaration, ...). The CLI prints these to
/// stderr as "file:line:column: warning: message".
struct Warning {
  SourceLocation where;
  std::string message;
  std::string str() const { return where.str() + ": warning: " + message; }
};

// ---------------------------------------------------------------------------------------------
// Declarations

/// A type from (:types ...). `parents` holds indices into Domain::types; usually exactly one
/// (`(either a b)` as a supertype yields several). `object` has no parents.
struct TypeDecl {
  std::string name;
  std::vector<int> parents;
  SourceLocation where;
};

/// A typed variable or object: `?x - (either truck plane)` gives types {truck, plane}; an untyped
/// one gets {kObjectType}. Entries are indices into Domain::types. A value of this variable must be
/// an object of (a subtype of) at least one of the listed types.
struct TypedName {
  std::string name;        ///< "?x" for variables, "truck1" for objects/constants
  std::vector<int> types;  ///< never empty after parsing
  SourceLocation where;
};

/// A predicate from (:predicates ...).
struct PredicateDecl {
  std::string name;
  std::vector<TypedName> params;
  SourceLocation where;
};

/// A numeric function (fluent) from (:functions ...). `- number` is the only supported value type
/// (object fluents are rejected with a ParseError).
struct FunctionDecl {
  std::string name;
  std::vector<TypedName> params;
  SourceLocation where;
};

enum class ModuleKind {
  ConditionChecker,  ///< `conditionchecker`: double f(...) — cost < INFINITE_COST means "holds"
  Effect,            ///< `effect`: int f(..., std::vector<double>& writtenVars)
  Cost,              ///< `cost`: double f(...) used as a duration/cost value
};

const char* to_string(ModuleKind kind);

// ---------------------------------------------------------------------------------------------
// Terms, atoms, expressions

/// An argument: a variable or an object/constant.
struct Term {
  enum class Kind { Variable, Object };
  Kind kind = Kind::Object;
  std::string name;  ///< "?x" or "truck1" (as lower-cased text, for messages)
  /// Variable: index into the enclosing scope's variable slots. Slots 0..n-1 are the action's
  /// (or module declaration's) parameters; each quantifier (forall/exists) introduces further
  /// slots numbered after them, unique within the action/goal, so a grounder can keep one binding
  /// vector of size Action::num_slots (Problem::goal_num_slots for goals).
  int slot = -1;
  /// Object: index into Problem::objects, which lists the domain's constants first (in
  /// Domain::constants order), so inside domain actions constant i has object index i.
  int object = -1;
  SourceLocation where;
};

/// A numeric fluent term `(f a1 ... an)`; arguments are variables or objects.
struct FluentTerm {
  int function = -1;  ///< index into Domain::functions
  std::vector<Term> args;
  SourceLocation where;
};

/// A predicate atom `(p a1 ... an)`.
struct Atom {
  int predicate = -1;  ///< index into Domain::predicates
  std::vector<Term> args;
  SourceLocation where;
};

/// A module call in square brackets: `[checkTransit ?x ?y ?g]`.
struct ModuleCall {
  int module = -1;  ///< index into Domain::modules
  std::vector<Term> args;
  SourceLocation where;
};

/// A numeric expression tree.
struct NumericExpr {
  enum class Kind {
    Number,     ///< `value`
    Fluent,     ///< `fluent`
    Duration,   ///< `?duration` (only inside durative actions)
    TotalTime,  ///< `(total-time)` (only in :metric)
    Module,     ///< `[costModule args]` — a Cost (or ConditionChecker) module's return value
    Add,        ///< children[0] + children[1] (+ ... n-ary as written)
    Sub,        ///< children[0] - children[1]
    Mul,        ///< product of children
    Div,        ///< children[0] / children[1]
    Neg,        ///< -children[0]
  };
  Kind kind = Kind::Number;
  double value = 0.0;
  FluentTerm fluent;
  ModuleCall module;
  std::vector<NumericExpr> children;
  SourceLocation where;
};

enum class CompareOp { Less, LessEq, Equal, GreaterEq, Greater };
const char* to_string(CompareOp op);
/// `a op b`; false whenever an operand is NaN. Shared by the search (ground conditions) and the
/// validator (lifted conditions), which must agree on every comparison.
bool compare(CompareOp op, double a, double b);

/// A PDDL/M module from (:modules ...):
///   (name ?p1 - t1 ... [(fluent ?pi ...)...] conditionchecker|effect|cost function@library)
/// For Effect modules `written` lists, in declaration order, the fluents the module writes: the
/// i-th value of the module's writtenVars vector is assigned to written[i] (its arguments are the
/// module's own parameters or constants).
struct ModuleDecl {
  std::string name;  ///< lower-case identifier used inside [ ... ]
  std::vector<TypedName> params;
  std::vector<FluentTerm> written;  ///< only for ModuleKind::Effect
  ModuleKind kind = ModuleKind::ConditionChecker;
  std::string function;  ///< C symbol, case preserved: "checkTransit"
  std::string library;   ///< file name as written, case preserved: "libTraj.so"
  SourceLocation where;
};

// ---------------------------------------------------------------------------------------------
// Conditions and effects

/// When a condition is checked / an effect happens. Plain actions use None.
enum class TimeSpec : int { None = 0, AtStart = 1, OverAll = 2, AtEnd = 3 };
const char* to_string(TimeSpec t);

/// A goal description (precondition, goal, `when` condition) as a tree.
struct Condition {
  enum class Kind {
    True,     ///< empty condition `()` / `(and)`
    And,      ///< all children
    Or,       ///< any child
    Not,      ///< children[0] negated
    Imply,    ///< children[0] -> children[1]
    Exists,   ///< `variables` bound, children[0]
    Forall,   ///< `variables` bound, children[0]
    Atom,     ///< `atom`
    Equals,   ///< `(= t1 t2)` on objects: terms[0] == terms[1]
    Compare,  ///< numeric `(op lhs rhs)`: exprs[0] op exprs[1]
    Module,   ///< `[module args]` — true iff the checker's cost < INFINITE_COST
  };
  Kind kind = Kind::True;
  std::vector<Condition> children;
  std::vector<TypedName> variables;  ///< Exists/Forall; their Term slots are listed in var_slots
  std::vector<int> var_slots;        ///< slot of variables[i]
  Atom atom;
  std::vector<Term> terms;  ///< Equals
  CompareOp op = CompareOp::Equal;
  std::vector<NumericExpr> exprs;  ///< Compare: lhs, rhs
  ModuleCall module;
  SourceLocation where;
};

/// An effect tree.
struct Effect {
  enum class Kind {
    And,        ///< all children (empty = no effect)
    Add,        ///< make `atom` true
    Delete,     ///< make `atom` false  (`(not (p ...))`)
    Forall,     ///< for every binding of `variables`: children[0]
    When,       ///< if `condition` then children[0]
    Assign,     ///< fluent := value
    Increase,   ///< fluent += value
    Decrease,   ///< fluent -= value
    ScaleUp,    ///< fluent *= value
    ScaleDown,  ///< fluent /= value
    Module,     ///< run the Effect module; its writtenVars go to ModuleDecl::written
  };
  Kind kind = Kind::And;
  std::vector<Effect> children;
  std::vector<TypedName> variables;  ///< Forall
  std::vector<int> var_slots;        ///< slot of variables[i]
  Condition condition;               ///< When
  /// When, in a durative action: the time at which `condition` is evaluated (PDDL 2.1
  /// `(when (at start c) (at end e))`); TimeSpec::None in plain actions.
  TimeSpec condition_time = TimeSpec::None;
  Atom atom;          ///< Add/Delete
  FluentTerm fluent;  ///< numeric effects: the target
  NumericExpr value;  ///< numeric effects: the right-hand side
  ModuleCall module;  ///< Module
  SourceLocation where;
};

struct TimedCondition {
  TimeSpec when = TimeSpec::None;
  Condition condition;
};

struct TimedEffect {
  TimeSpec when = TimeSpec::None;  ///< never OverAll (continuous effects are rejected)
  Effect effect;
};

/// One conjunct of a durative action's :duration, `(op ?duration value)`. Most domains have a
/// single `=` constraint; `(and (>= ?duration a) (<= ?duration b))` gives two.
struct DurationConstraint {
  CompareOp op = CompareOp::Equal;
  NumericExpr value;  ///< may be a Module expression: `(= ?duration [costDrive ?a ?b])`
  SourceLocation where;
};

/// An operator schema. Plain `:action`s have durative == false, no duration constraints, and all
/// conditions/effects at TimeSpec::None. The semantics the planner implements for durative actions
/// are sequential: at-start conditions hold in the state before the action, at-start effects are
/// applied, over-all and at-end conditions hold in the resulting state, then at-end effects are
/// applied; no other action happens in between.
struct Action {
  std::string name;
  bool durative = false;
  std::vector<TypedName> params;  ///< slots 0..params.size()-1
  int num_slots = 0;              ///< params plus all quantified variables in this action
  std::vector<DurationConstraint> duration;
  std::vector<TimedCondition> conditions;  ///< conjunction; at most one per TimeSpec
  std::vector<TimedEffect> effects;        ///< at most one per TimeSpec
  SourceLocation where;
};

// ---------------------------------------------------------------------------------------------
// Domain and problem

struct Domain {
  std::string name;
  std::string file;  ///< path as given to the parser; modules resolve from its folder
  std::set<std::string> requirements;  ///< lower-case, with ':' — ":typing", ":modules", ...
  std::vector<TypeDecl> types;         ///< types[kObjectType] is `object`
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;
  std::vector<ModuleDecl> modules;
  std::vector<Action> actions;
  SourceLocation where;

  /// Index of a (lower-case) name, or -1.
  int find_type(const std::string& name) const;
  int find_predicate(const std::string& name) const;
  int find_function(const std::string& name) const;
  int find_module(const std::string& name) const;
  int find_constant(const std::string& name) const;
  int find_action(const std::string& name) const;
  /// True iff `type` is `ancestor` or (transitively) derives from it.
  bool is_subtype(int type, int ancestor) const;
};

/// `(fn@lib arg ...)` from :moduleoptions / :moduleexitoptions. As in TFD/M, the module's
/// init/exit function receives argc = args.size() + 1 and argv = {"fn@lib", args...}.
struct ModuleOption {
  std::string function;           ///< case preserved
  std::string library;            ///< case preserved
  std::vector<std::string> args;  ///< case preserved, as written
  SourceLocation where;
};

/// Initial numeric value `(= (f a1 ... an) value)`; arguments are objects (Term::Kind::Object).
struct FluentValue {
  FluentTerm fluent;
  double value = 0.0;
};

struct Metric {
  enum class Direction { None, Minimize, Maximize };
  Direction direction = Direction::None;  ///< None: no :metric given
  NumericExpr expr;                       ///< may contain TotalTime
  SourceLocation where;
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::string file;
  /// Every object of the task: Domain::constants first (same order), then the problem's
  /// :objects. A problem object repeating a constant's name is merged (with a warning).
  std::vector<TypedName> objects;
  std::vector<Atom> init;  ///< ground atoms true initially (all others false)
  /// Ground numeric values. Fluents not listed are read as 0 (TFD/M behaviour; the parser warns
  /// once per function that is used but never initialised — see docs/pddl.md).
  std::vector<FluentValue> init_values;
  Condition goal;
  int goal_num_slots = 0;  ///< quantified variables in the goal
  Metric metric;
  std::vector<ModuleOption> module_options;       ///< :moduleoptions — init calls
  std::vector<ModuleOption> module_exit_options;  ///< :moduleexitoptions — exit calls
  SourceLocation where;

  int find_object(const std::string& name) const;  ///< index into objects, or -1
};

}  // namespace attache::symbolic
