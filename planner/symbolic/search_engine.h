#pragma once
// Common machinery of the search engines: state registry, per-state search nodes, successor
// generation and application, goal test, limits, progress and plan extraction.

#include <chrono>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "planner/symbolic/module_oracle.h"
#include "planner/symbolic/operator_applier.h"
#include "planner/symbolic/search_common.h"
#include "planner/symbolic/state_registry.h"
#include "planner/symbolic/successor_generator.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

class SearchEngine {
 public:
  /// References must outlive the engine. `modules` may be null for module-free tasks.
  SearchEngine(const GroundTask& task, const SuccessorGenerator& generator, ModuleOracle* modules,
               const SearchLimits& limits);
  virtual ~SearchEngine() = default;
  SearchEngine(const SearchEngine&) = delete;
  SearchEngine& operator=(const SearchEngine&) = delete;

  /// Runs the search once. Not thread-safe; call from one thread.
  SearchStatus run();

  /// Operators of the plan found by run() (empty unless Solved).
  const std::vector<OperatorId>& plan() const { return plan_; }
  /// Cost of the found plan along the search's own path.
  double plan_cost() const { return plan_cost_; }
  const SearchStatistics& statistics() const { return stats_; }
  std::size_t memory_bytes() const;

 protected:
  enum class NodeStatus : std::uint8_t { New, Open, Closed, DeadEnd };

  virtual SearchStatus search() = 0;

  /// Registers `state`, growing the node arrays for a new id.
  std::pair<StateId, bool> register_state(const Word* state);
  bool is_goal(const StateView& state);
  /// Applicable operators of `state` whose cheap runtime conditions (numeric, start) hold.
  void applicable_operators(const StateView& state, std::vector<OperatorId>& out);
  /// Checks cancellation, time and node limits. Call once per expansion.
  bool limit_reached(SearchStatus* why);
  void note_h(double h);  ///< progress bookkeeping: records a newly evaluated h
  void set_solution(StateId goal);
  double elapsed() const;

  const GroundTask& task_;
  const SuccessorGenerator& generator_;
  ModuleOracle* modules_;
  SearchLimits limits_;
  StateLayout layout_;
  StateRegistry registry_;
  OperatorApplier applier_;
  StateBuffer scratch_;

  std::vector<StateId> parent_;
  std::vector<OperatorId> creating_op_;
  std::vector<double> g_;
  std::vector<NodeStatus> status_;
  /// States reached from parent_[s] by several operators at once (a lookahead): the operators,
  /// in order, the last one being creating_op_[s]. set_solution() expands them.
  std::unordered_map<StateId, std::vector<OperatorId>> macro_ops_;

  SearchStatistics stats_;
  std::vector<OperatorId> plan_;
  double plan_cost_ = 0.0;
  double best_h_ = kInfinity;

 private:
  std::chrono::steady_clock::time_point start_time_;
  double last_progress_ = 0.0;
  std::int64_t last_improvement_expanded_ = 0;  ///< stats_.expanded when best_h_ last improved
};

}  // namespace attache::symbolic
