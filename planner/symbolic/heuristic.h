#pragma once
// Heuristic interface of the search, plus the trivial goal-count heuristic.

#include <vector>

#include "planner/symbolic/state.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

class Heuristic {
 public:
  virtual ~Heuristic() = default;

  /// Estimated cost from `state` to a goal state; kInfinity when the state is recognised as a dead
  /// end. When `preferred` is non-null, appends the preferred operators (helpful actions) that are
  /// applicable in `state`, without duplicates. Not thread-safe: implementations keep scratch data.
  virtual double evaluate(const StateView& state, std::vector<OperatorId>* preferred) = 0;

  /// Short name for statistics ("ff", "goalcount").
  virtual const char* name() const = 0;
};

/// Number of unsatisfied propositional goal literals (numeric/module goals count once if false).
class GoalCountHeuristic final : public Heuristic {
 public:
  explicit GoalCountHeuristic(const GroundTask& task) : task_(task) {}
  double evaluate(const StateView& state, std::vector<OperatorId>* preferred) override;
  const char* name() const override { return "goalcount"; }

 private:
  const GroundTask& task_;
};

}  // namespace attache::symbolic
