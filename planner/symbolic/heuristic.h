#pragma once
// Heuristic interface of the search, plus the trivial goal-count heuristic.

#include <vector>

#include "planner/symbolic/state.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

/// One operator of a relaxed plan: `cost` is the relaxed (h_add) cost of the atom the
/// extraction chose it for, an order in which the plan's operators can become applicable.
struct RelaxedPlanStep {
  double cost;
  OperatorId op;
};

class Heuristic {
 public:
  virtual ~Heuristic() = default;

  /// Estimated cost from `state` to a goal state; kInfinity when the state is recognised as a dead
  /// end. When `preferred` is non-null, appends the preferred operators (helpful actions) that are
  /// applicable in `state`, without duplicates. Not thread-safe: implementations keep scratch data.
  virtual double evaluate(const StateView& state, std::vector<OperatorId>* preferred) = 0;

  /// Short name for statistics ("ff", "goalcount").
  virtual const char* name() const = 0;

  /// The operators of the relaxed plan behind the last finite evaluate() value, each with the
  /// relaxed cost of the atom it was chosen for (cheapest first is a valid order to try them);
  /// null for heuristics that build no relaxed plan. Valid until the next evaluate().
  virtual const std::vector<RelaxedPlanStep>* relaxed_plan() const { return nullptr; }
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
