#pragma once
// The search's view of PDDL/M modules: evaluate a ground module call in a state. The implementation
// (planner/symbolic/module_cache.h) sits on top of the module loader/facade, memoizes results and
// keeps per-module statistics; tests substitute fakes.

#include <vector>

#include "planner/symbolic/state.h"

namespace attache::symbolic {

class ModuleOracle {
 public:
  virtual ~ModuleOracle() = default;

  /// Calls the condition checker or cost module behind `call` with the state `state` visible
  /// through the callbacks. Returns the module's cost; kInfinity means "does not hold".
  /// `relaxed` is passed on (0 = exact answer, as TFD/M). Not thread-safe.
  virtual double evaluate(ModuleCallId call, const StateView& state, int relaxed) = 0;

  /// Runs the effect module behind `call` in `state`. `written` arrives sized to the call's written
  /// fluents and holds their current values; the module overwrites them. Returns false when the
  /// module asks to leave the state unchanged. Not thread-safe.
  virtual bool apply_effect(ModuleCallId call, const StateView& state,
                            std::vector<double>& written) = 0;

  /// Whether the module behind `call` computes a meaningful relaxed answer, so the heuristic may
  /// ask it (with relaxed = 1) instead of assuming the condition holds.
  virtual bool supports_relaxed(ModuleCallId call) const = 0;
};

}  // namespace attache::symbolic
