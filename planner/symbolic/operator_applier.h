#pragma once
// Builds successor states: checks an operator's runtime conditions, computes its duration and
// cost, runs its effect phases (calling effect modules) and writes the resulting packed state.

#include <vector>

#include "planner/symbolic/module_oracle.h"
#include "planner/symbolic/state.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

/// Duration and cost of one applied operator.
struct AppliedStep {
  double duration = 0.0;  ///< 0 for plain actions
  double cost = 0.0;
};

class OperatorApplier {
 public:
  /// `modules` may be null for tasks without modules. Holds references; not thread-safe (scratch).
  OperatorApplier(const GroundTask& task, const StateLayout& layout, ModuleOracle* modules);

  /// Numeric conditions of the start phase hold in `state` (cheap, no modules). Operators in a
  /// task's successor list have their propositional precondition checked by the generator.
  bool start_numeric_holds(const GroundOperator& op, const StateView& state) const;

  /// Applies `op` in `state` (whose propositional precondition must hold): checks the remaining
  /// start conditions (numeric, then modules), applies the start effects, checks the end
  /// conditions in the mid state, applies the end effects. On success writes the successor into
  /// `out` and returns true; returns false (out unspecified) when a runtime condition fails.
  bool apply(const GroundOperator& op, const StateView& state, StateBuffer& out, AppliedStep* step);

 private:
  bool group_fires(const EffectGroup& g, const StateView& phase_state, const StateView& start_state,
                   double duration);
  void run_phase(const Phase& phase, const StateView& phase_state, const StateView& start_state,
                 double duration, StateBuffer& out);

  const GroundTask& task_;
  const StateLayout& layout_;
  ModuleOracle* modules_;
  StateBuffer mid_;
  std::vector<const EffectGroup*> firing_;
  std::vector<double> written_;
  std::vector<std::pair<FluentId, double>> numeric_updates_;
};

}  // namespace attache::symbolic
