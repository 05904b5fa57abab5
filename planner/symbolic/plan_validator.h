#pragma once
// Independent plan validator: replays a plan from the initial state over the lifted AST (its own
// state representation and evaluator — it shares no code with grounding or search), re-checking
// every condition including module conditions (through the ModuleRuntime), applying every effect
// including effect modules, and finally the goal. Reports the first step that fails and why.
//
// Semantics (the same the planner implements, see pddl_ast.h):
//  * plain actions: precondition in the current state, then the effects (PDDL 2.1: every
//    right-hand side and `when` condition evaluated in the state before, deletes before adds);
//  * durative actions, sequential: the :duration is evaluated in the state before the action and
//    must match the plan's [d]; at-start conditions hold in the state before; at-start effects;
//    over-all and at-end conditions hold in the resulting state; at-end effects. No two steps
//    overlap: a step may not start before the previous one ended (within the tolerance);
//  * steps without a start time start when the previous step ends; steps without [d] take the
//    duration the domain gives them (kPlainActionDuration for plain actions, as the planner
//    prints them: `0.000: (a) [1.000]`, `1.000: (b) [1.000]`);
//  * uninitialised fluents read 0 (TFD/M behaviour).

#include <string>
#include <vector>

#include "planner/symbolic/lifted_evaluator.h"
#include "planner/symbolic/lifted_state.h"
#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/pddl_ast.h"
#include "planner/symbolic/plan_reader.h"

namespace attache::symbolic {

/// Absolute slack for start times and durations written with few decimals ("[1.000]").
constexpr double kDefaultTimeTolerance = 1e-3;
/// Duration of a plain (:action) step whose plan line gives none: IPC sequential plans count
/// one time unit per step.
constexpr double kPlainActionDuration = 1.0;

struct ValidationOptions {
  double time_tolerance = kDefaultTimeTolerance;
};

struct ValidationResult {
  bool valid = false;
  /// 0-based index of the first failing step; -1 when every step applied (then, if !valid,
  /// the goal is not reached).
  int failed_step = -1;
  std::string reason;            ///< why, e.g. "at-start condition: (on box1 table1) is false"
  SourceLocation step_where;     ///< the failing step in the plan file
  SourceLocation culprit_where;  ///< the failing condition/effect in the domain or problem file
  std::size_t steps_applied = 0;
  std::vector<double> starts;     ///< per applied step: the start time used
  std::vector<double> durations;  ///< per applied step: the duration used
  double makespan = 0.0;          ///< end of the last step
  bool has_metric = false;
  double metric = 0.0;  ///< the problem's :metric in the final state (total-time = makespan)
  std::vector<std::string> warnings;  ///< module failures met on the way
  LiftedState final_state;            ///< after the last applied step
};

/// One validator per (domain, problem); validate() may be called repeatedly. Not thread-safe.
class PlanValidator {
 public:
  /// `modules` must be non-null (and init() called) when the domain declares modules; the
  /// caller owns it. The references must outlive the validator.
  PlanValidator(const Domain& domain, const Problem& problem, ModuleRuntime* modules,
                ValidationOptions options = {});

  ValidationResult validate(const Plan& plan);

 private:
  struct StepTimes {
    double start = 0.0;
    double duration = 0.0;
  };
  /// Checks timing, argument types and duration of `step`; fills `times`. Empty string = ok.
  std::string check_step_header(const PlanStep& step, const LiftedState& s, double previous_start,
                                double previous_end, StepTimes& times, SourceLocation& culprit);
  /// Returns false (and fills the result's reason) if a condition of `action` timed `when` fails.
  bool check_conditions(const Action& action, TimeSpec when, const LiftedState& s, Bindings& b,
                        double duration, ValidationResult& r);
  bool apply_effects(const Action& action, TimeSpec when, LiftedState& s,
                     const LiftedState& start_state, Bindings& b, double duration,
                     ValidationResult& r);

  const Domain& domain_;
  const Problem& problem_;
  ValidationOptions options_;
  LiftedEvaluator eval_;
};

}  // namespace attache::symbolic
