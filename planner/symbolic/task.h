#pragma once
// The grounded planning task: what the search works on after planner/symbolic/grounder.h has
// instantiated a lifted Domain/Problem (planner/symbolic/pddl_ast.h).
//
// Representation:
//  * State atoms (fluent, reachable ground predicates) are numbered 0..num_atoms-1 and stored as a
//    bitset; atoms that are static (never changed by an operator) are compiled away, but kept in
//    the FactTable so modules can still ask for them through the callbacks.
//  * State fluents (ground numeric functions that some effect writes) are numbered
//    0..num_fluents-1 and stored as a vector of doubles. Static numeric functions are folded into
//    constants; "metric only" fluents such as (total-cost) become operator costs and are not part
//    of the state (they would defeat duplicate detection).
//  * Every operator has the sequential durative-action structure: a start phase and an end phase.
//    Plain PDDL actions use only the start phase (`durative == false`).
//
// The structures are plain data, immutable after grounding, and safe to read from several threads.

#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "planner/symbolic/pddl_ast.h"

namespace attache::symbolic {

using AtomId = std::int32_t;        ///< index of a state atom
using FluentId = std::int32_t;      ///< index of a state fluent (numeric state variable)
using OperatorId = std::int32_t;    ///< index into GroundTask::operators
using ModuleCallId = std::int32_t;  ///< index into GroundTask::module_calls

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// A ground predicate or function: symbol index (Domain::predicates / Domain::functions) plus
/// object indices (Problem::objects).
struct GroundName {
  int symbol = -1;
  std::vector<int> args;
  bool operator==(const GroundName& o) const { return symbol == o.symbol && args == o.args; }
};

struct GroundNameHash {
  std::size_t operator()(const GroundName& n) const;
};

/// A ground numeric expression, compiled to postfix code so evaluation is a tight loop.
struct NumericExpression {
  enum class Op : std::uint8_t {
    Constant,  ///< push `value`
    Fluent,    ///< push state fluent `index`
    Duration,  ///< push the operator's duration (only inside durative operators)
    Module,    ///< push the result of cost/condition module call `index` in the evaluation state
    Add,
    Sub,
    Mul,
    Div,
    Neg,
  };
  struct Instr {
    Op op = Op::Constant;
    std::int32_t index = 0;
    double value = 0.0;
  };
  std::vector<Instr> code;

  static NumericExpression constant(double v);
  bool is_constant() const { return code.size() == 1 && code[0].op == Op::Constant; }
  double constant_value() const { return code.empty() ? 0.0 : code[0].value; }
  /// True iff the expression calls a module (its value then depends on a module, maybe on state).
  bool uses_modules() const;
  /// True iff evaluating it reads a state fluent, the duration or a module.
  bool is_dynamic() const { return !is_constant(); }
};

/// `lhs op rhs` on numbers. NaN (undefined) operands make every comparison false.
struct NumericCondition {
  CompareOp op = CompareOp::Equal;
  NumericExpression lhs;
  NumericExpression rhs;
};

/// A conjunction checked at run time (not compiled into the successor generator).
struct RuntimeCondition {
  std::vector<AtomId> pos;  ///< atoms that must be true
  std::vector<AtomId> neg;  ///< atoms that must be false
  std::vector<NumericCondition> numeric;
  std::vector<ModuleCallId> modules;      ///< condition checkers that must return < INFINITE_COST
  std::vector<ModuleCallId> modules_neg;  ///< `(not [m ...])`: must return INFINITE_COST
  bool empty() const {
    return pos.empty() && neg.empty() && numeric.empty() && modules.empty() && modules_neg.empty();
  }
};

enum class NumericEffectOp : std::uint8_t { Assign, Increase, Decrease, ScaleUp, ScaleDown };

struct NumericEffect {
  FluentId target = -1;
  NumericEffectOp op = NumericEffectOp::Assign;
  NumericExpression value;
};

/// A group of effects sharing one (possibly empty) condition.
struct EffectGroup {
  RuntimeCondition condition;  ///< empty for unconditional effects
  /// A disjunctive condition whose effects must happen at most once (numeric or module effects):
  /// the group fires iff `condition` holds and, when this is non-empty, one of the alternatives
  /// holds too. Purely propositional disjunctive effects are split into one group per disjunct.
  std::vector<RuntimeCondition> alternatives;
  /// Durative operators: evaluate `condition` in the state before the operator started
  /// (`(when (at start c) (at end e))`) instead of the state the phase begins in.
  bool condition_at_start = false;
  std::vector<AtomId> add;
  std::vector<AtomId> del;
  std::vector<NumericEffect> numeric;
  std::vector<ModuleCallId>
      modules;  ///< effect modules; their writtenVars go to the call's targets
};

/// One phase of an operator: a runtime check on the state the phase begins in, then effects that
/// are all evaluated in that state and applied together (deletes before adds, PDDL semantics).
struct Phase {
  RuntimeCondition check;
  EffectGroup unconditional;  ///< condition always empty
  std::vector<EffectGroup> conditional;
  bool has_effects() const;
};

/// A ground operator (an instantiated :action or :durative-action; a disjunctive precondition
/// yields one operator per disjunct, all with the same name).
struct GroundOperator {
  std::string name;  ///< "(pick-up box1 table1 g0)"
  int schema = -1;   ///< index into Domain::actions; -1 for the planner's own goal operators
  std::vector<int> args;
  bool durative = false;
  /// Propositional precondition on the state the operator is applied in, compiled from the at-start
  /// conditions and from over-all/at-end atoms no start effect can touch. Sorted, disjoint.
  std::vector<AtomId> pre_pos;
  std::vector<AtomId> pre_neg;
  Phase start;  ///< plain actions: the whole action (start.check holds numeric/module conditions)
  Phase end;    ///< durative only: end.check holds over-all + at-end conditions on the mid state
  /// Duration (durative only): the value is computed in the state the operator starts in.
  NumericExpression duration;
  /// Cost under the task's metric, computed in the state the operator is applied in. Constant for
  /// most tasks; may read fluents, ?duration or cost modules.
  NumericExpression cost;
  /// Artificial operator (goal disjunct); never printed in plans.
  bool artificial = false;
  /// True iff applying the operator calls a module anywhere (checks, effects, duration, cost).
  bool uses_modules = false;
};

/// A ground module call: a declared module applied to objects.
struct GroundModuleCall {
  int module = -1;  ///< index into Domain::modules
  std::vector<int> args;
  /// Effect modules: the state fluent receiving writtenVars[i] (-1 when that fluent can never be
  /// read, e.g. it was declared but not used: the value is then dropped).
  std::vector<FluentId> written;
};

/// Where a ground predicate's truth value lives.
struct FactInfo {
  enum class Kind : std::uint8_t { StaticFalse, StaticTrue, State };
  Kind kind = Kind::StaticFalse;
  AtomId atom = -1;  ///< Kind::State
};

/// Where a ground function's value lives.
struct FluentInfo {
  enum class Kind : std::uint8_t { Constant, State };
  Kind kind = Kind::Constant;
  FluentId fluent = -1;  ///< Kind::State
  double value = 0.0;    ///< Kind::Constant (0 when never initialised, as TFD/M)
};

/// How a plan's cost is measured.
enum class CostKind : std::uint8_t {
  Unit,       ///< no metric, plain actions: every operator costs 1
  TotalTime,  ///< sequential makespan: the sum of durations
  Metric,     ///< a linear :metric over cost fluents (and total-time)
};

struct GroundTask {
  std::string domain_name;
  std::string problem_name;
  std::vector<std::string> object_names;
  std::vector<std::string> predicate_names;
  std::vector<std::string> function_names;

  std::vector<GroundName> atoms;    ///< state atom names
  std::vector<GroundName> fluents;  ///< state fluent names
  std::vector<GroundOperator> operators;
  std::vector<GroundModuleCall> module_calls;

  std::vector<AtomId> init_atoms;   ///< true initially (sorted)
  std::vector<double> init_values;  ///< one per state fluent

  /// Goal: propositional part (sorted) plus runtime-checked numeric/module conditions. A
  /// disjunctive goal becomes the single artificial atom reached by artificial operators.
  std::vector<AtomId> goal_pos;
  std::vector<AtomId> goal_neg;
  RuntimeCondition goal_check;  ///< numeric and module parts of the goal (pos/neg empty)

  CostKind cost_kind = CostKind::Unit;
  bool has_durative = false;
  bool has_modules = false;
  /// Every operator cost is a constant (no state/module dependence).
  bool constant_costs = true;

  /// Ground predicate/function lookup for module callbacks and the validator: every reachable and
  /// static fact, plus all ground functions that have a value.
  std::unordered_map<GroundName, FactInfo, GroundNameHash> facts;
  std::unordered_map<GroundName, FluentInfo, GroundNameHash> functions;

  int num_atoms() const { return static_cast<int>(atoms.size()); }
  int num_fluents() const { return static_cast<int>(fluents.size()); }
  int num_operators() const { return static_cast<int>(operators.size()); }

  /// "(at truck1 depot0)" for a ground name.
  std::string predicate_string(const GroundName& n) const;
  std::string function_string(const GroundName& n) const;
  std::string atom_string(AtomId a) const { return predicate_string(atoms[a]); }
  std::string fluent_string(FluentId f) const { return function_string(fluents[f]); }
  /// Lookup of a ground predicate; StaticFalse for anything unknown.
  FactInfo find_fact(const GroundName& n) const;
  FluentInfo find_function(const GroundName& n) const;
};

/// Counts for reports and tests.
struct GroundingStats {
  int schemas = 0;
  int reachable_atoms = 0;    ///< relaxed-reachable fluent atoms
  int static_atoms = 0;       ///< true static atoms
  int candidate_actions = 0;  ///< ground actions reached by the relaxed exploration
  int pruned_actions = 0;     ///< of those: precondition simplified to false / no effect
  int operators = 0;          ///< final ground operators (after DNF splitting)
  int state_fluents = 0;
  int module_calls = 0;
  double seconds = 0.0;
};

}  // namespace attache::symbolic
