#pragma once
// Evaluation of ground numeric expressions and runtime conditions in a packed state.

#include "planner/symbolic/module_oracle.h"
#include "planner/symbolic/state.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

/// Value of `e` in `state`. `duration` replaces ?duration; module calls go to `modules` (must be
/// non-null when the expression contains any). Division by zero yields NaN (the comparison using
/// it is then false).
double evaluate(const NumericExpression& e, const StateView& state, double duration,
                ModuleOracle* modules);

/// True iff every numeric comparison of `c` holds (atoms and modules are not looked at).
bool numeric_conditions_hold(const RuntimeCondition& c, const StateView& state, double duration,
                             ModuleOracle* modules);

/// True iff every atom literal of `c` holds.
inline bool atom_conditions_hold(const RuntimeCondition& c, const StateView& state) {
  for (AtomId a : c.pos) {
    if (!state.atom(a)) return false;
  }
  for (AtomId a : c.neg) {
    if (state.atom(a)) return false;
  }
  return true;
}

/// True iff every module condition of `c` returns a finite cost.
bool module_conditions_hold(const RuntimeCondition& c, const StateView& state,
                            ModuleOracle* modules);

/// Applies a numeric effect operation to `current` with operand `v`.
double apply_numeric_op(NumericEffectOp op, double current, double v);

}  // namespace attache::symbolic
