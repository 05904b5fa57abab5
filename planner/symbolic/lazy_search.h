#pragma once
// Lazy (deferred-evaluation) greedy best-first search, as Fast Downward's lazy_greedy: a state's
// successors enter the open lists as (parent, operator) pairs ranked by the parent's heuristic
// value; a successor is only built — and its module conditions only checked — when it is taken
// off an open list. With preferred operators, each heuristic gets a second open list holding only
// preferred successors, and every improvement of a best heuristic value boosts those lists.

#include <vector>

#include "planner/symbolic/heuristic.h"
#include "planner/symbolic/open_list.h"
#include "planner/symbolic/search_engine.h"

namespace attache::symbolic {

struct LazySearchOptions {
  /// One or more heuristics (not owned); several are alternated (LAMA-style).
  std::vector<Heuristic*> heuristics;
  bool preferred_operators = true;
  int boost = 1000;  ///< Fast Downward's default for lazy_greedy
  /// With several heuristics: after this many evaluations, if more than
  /// `retire_dead_end_fraction` of the evaluated states were dead ends (found by the first
  /// heuristic), the other heuristics' queues are dropped and those heuristics no longer
  /// evaluated. Their entries are ranked by the parent's value only, so on such tasks they keep
  /// popping successors that the first heuristic then rejects (crew planning: half of all
  /// evaluations). 0 never retires.
  std::int64_t retire_check_evaluations = 2000;
  double retire_dead_end_fraction = 0.25;
};

class LazySearch final : public SearchEngine {
 public:
  LazySearch(const GroundTask& task, const SuccessorGenerator& generator, ModuleOracle* modules,
             const SearchLimits& limits, LazySearchOptions options);

 private:
  struct Entry {
    StateId parent;
    OperatorId op;
  };

  SearchStatus search() override;
  /// Evaluates `state`; false for a dead end. Fills h_ and the preferred mark.
  bool evaluate(const StateView& state);
  void expand(StateId id, const StateView& state);
  /// Applies the retire rule of LazySearchOptions once, after retire_check_evaluations.
  void maybe_retire_secondary();

  LazySearchOptions options_;
  AlternationOpenList<Entry> open_;
  std::vector<int> regular_list_;    ///< per heuristic
  std::vector<int> preferred_list_;  ///< per heuristic, or -1
  std::vector<double> h_;            ///< per heuristic, of the state being expanded
  std::vector<double> best_;         ///< per heuristic
  std::size_t active_ = 0;           ///< heuristics [0, active_) are evaluated and queued
  bool retire_checked_ = false;
  std::vector<OperatorId> preferred_;
  std::vector<std::uint32_t> preferred_mark_;
  std::uint32_t mark_epoch_ = 0;
  std::vector<OperatorId> ops_;
};

}  // namespace attache::symbolic
