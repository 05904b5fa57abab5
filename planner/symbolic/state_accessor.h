#pragma once
// The planner-side view of a state that module callbacks read through (planner/symbolic/
// module_runtime.h). The search implements it over its packed states, the plan validator over
// its own lifted state; modules never see it directly.

#include <functional>
#include <vector>

namespace attache::symbolic {

/// Read-only access to one state in terms of the lifted task: predicate/function indices into
/// Domain::predicates / Domain::functions and object indices into Problem::objects.
/// Implementations must be cheap to query and must not change while a module call runs.
/// Methods are called from the thread running the module call only.
class StateAccessor {
 public:
  virtual ~StateAccessor() = default;

  /// Truth of predicate(args). Atoms the task does not know about are false. `args` has the
  /// predicate's arity (the caller checks).
  virtual bool predicate_value(int predicate, const std::vector<int>& args) const = 0;

  /// Value of function(args) into `value`. Returns false when the fluent has no value (never
  /// initialised nor written); the caller then uses 0 (TFD/M semantics).
  virtual bool fluent_value(int function, const std::vector<int>& args, double& value) const = 0;

  /// Calls `visit` once for every atom true in the state, static atoms included.
  virtual void for_each_true_atom(
      const std::function<void(int predicate, const std::vector<int>& args)>& visit) const = 0;

  /// Calls `visit` once for every ground fluent that has a value, constant ones included.
  virtual void for_each_fluent(const std::function<void(int function, const std::vector<int>& args,
                                                        double value)>& visit) const = 0;
};

}  // namespace attache::symbolic
