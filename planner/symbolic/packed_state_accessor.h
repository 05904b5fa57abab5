#pragma once
// StateAccessor (planner/symbolic/state_accessor.h) over the search's packed states: module
// callbacks see state atoms and fluents from the packed words and static facts from the task's
// lookup tables, exactly as the lifted task defines them.

#include <utility>
#include <vector>

#include "planner/symbolic/state.h"
#include "planner/symbolic/state_accessor.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

/// Sorted views of a task's fact/function tables, built once and shared by accessors.
struct TaskFactIndex {
  explicit TaskFactIndex(const GroundTask& task);
  std::vector<std::pair<GroundName, FactInfo>> facts;        ///< sorted by (symbol, args)
  std::vector<std::pair<GroundName, FluentInfo>> functions;  ///< sorted by (symbol, args)
};

class PackedStateAccessor final : public StateAccessor {
 public:
  /// References must outlive the accessor. `state` can be re-pointed with set_state().
  PackedStateAccessor(const GroundTask& task, const TaskFactIndex& index)
      : task_(task), index_(index) {}

  void set_state(const StateView& state) { state_ = state; }

  bool predicate_value(int predicate, const std::vector<int>& args) const override;
  bool fluent_value(int function, const std::vector<int>& args, double& value) const override;
  void for_each_true_atom(
      const std::function<void(int predicate, const std::vector<int>& args)>& visit) const override;
  void for_each_fluent(const std::function<void(int function, const std::vector<int>& args,
                                                double value)>& visit) const override;

 private:
  const GroundTask& task_;
  const TaskFactIndex& index_;
  StateView state_;
  mutable GroundName key_;
};

}  // namespace attache::symbolic
