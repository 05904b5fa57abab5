#include "planner/symbolic/search_engine.h"

#include <algorithm>

#include "planner/symbolic/numeric_eval.h"

namespace attache::symbolic {

const char* to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::Solved:
      return "solved";
    case SearchStatus::Unsolvable:
      return "unsolvable";
    case SearchStatus::TimedOut:
      return "timeout";
    case SearchStatus::NodeLimit:
      return "node-limit";
    case SearchStatus::Cancelled:
      return "cancelled";
  }
  return "?";
}

SearchEngine::SearchEngine(const GroundTask& task, const SuccessorGenerator& generator,
                           ModuleOracle* modules, const SearchLimits& limits)
    : task_(task),
      generator_(generator),
      modules_(modules),
      limits_(limits),
      layout_(task),
      registry_(layout_),
      applier_(task, layout_, modules),
      scratch_(&layout_) {}

SearchStatus SearchEngine::run() {
  start_time_ = std::chrono::steady_clock::now();
  const SearchStatus status = search();
  stats_.search_seconds = elapsed();
  stats_.registered_states = registry_.size();
  return status;
}

double SearchEngine::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
}

std::pair<StateId, bool> SearchEngine::register_state(const Word* state) {
  auto result = registry_.insert(state);
  if (result.second) {
    parent_.push_back(kNoState);
    creating_op_.push_back(-1);
    g_.push_back(0.0);
    status_.push_back(NodeStatus::New);
  }
  return result;
}

bool SearchEngine::is_goal(const StateView& state) {
  for (AtomId a : task_.goal_pos) {
    if (!state.atom(a)) return false;
  }
  for (AtomId a : task_.goal_neg) {
    if (state.atom(a)) return false;
  }
  const RuntimeCondition& c = task_.goal_check;
  if (c.empty()) return true;
  return numeric_conditions_hold(c, state, 0.0, modules_) &&
         ((c.modules.empty() && c.modules_neg.empty()) ||
          module_conditions_hold(c, state, modules_));
}

void SearchEngine::applicable_operators(const StateView& state, std::vector<OperatorId>& out) {
  out.clear();
  generator_.applicable(state, out);
  std::sort(out.begin(), out.end());
  out.erase(std::remove_if(out.begin(), out.end(),
                           [&](OperatorId o) {
                             const GroundOperator& op = task_.operators[o];
                             return !op.start.check.numeric.empty() &&
                                    !applier_.start_numeric_holds(op, state);
                           }),
            out.end());
}

bool SearchEngine::limit_reached(SearchStatus* why) {
  if (limits_.cancel != nullptr && limits_.cancel->cancelled()) {
    *why = SearchStatus::Cancelled;
    return true;
  }
  if (limits_.node_limit > 0 && stats_.expanded >= limits_.node_limit) {
    *why = SearchStatus::NodeLimit;
    return true;
  }
  if (limits_.stall_limit > 0 &&
      stats_.expanded - last_improvement_expanded_ >= limits_.stall_limit) {
    *why = SearchStatus::NodeLimit;
    return true;
  }
  // The clock is read on every call (~20 ns, far below one expansion). Reading it only every 64th
  // expansion let a search with expensive expansions (module calls, large heuristics) overrun its
  // time limit by 64 expansions, and a lazy search popping duplicates, which do not count as
  // expansions, skip the check entirely (time limit missed by 24 % in test_search_bounds).
  {
    const double t = elapsed();
    if (limits_.time_limit_seconds > 0 && t >= limits_.time_limit_seconds) {
      *why = SearchStatus::TimedOut;
      return true;
    }
    if (limits_.progress && t - last_progress_ >= limits_.progress_interval_seconds) {
      last_progress_ = t;
      limits_.progress({stats_.expanded, stats_.generated, stats_.evaluated, best_h_, t});
    }
  }
  return false;
}

void SearchEngine::note_h(double h) {
  if (h < best_h_) {
    best_h_ = h;
    last_improvement_expanded_ = stats_.expanded;
    if (limits_.progress) {
      last_progress_ = elapsed();
      limits_.progress(
          {stats_.expanded, stats_.generated, stats_.evaluated, best_h_, last_progress_});
    }
  }
}

void SearchEngine::set_solution(StateId goal) {
  plan_.clear();
  plan_cost_ = g_[goal];
  for (StateId s = goal; parent_[s] != kNoState; s = parent_[s]) {
    const auto macro = macro_ops_.find(s);
    if (macro == macro_ops_.end()) {
      plan_.push_back(creating_op_[s]);
    } else {
      plan_.insert(plan_.end(), macro->second.rbegin(), macro->second.rend());
    }
  }
  std::reverse(plan_.begin(), plan_.end());
}

std::size_t SearchEngine::memory_bytes() const {
  return registry_.memory_bytes() +
         parent_.capacity() * (sizeof(StateId) + sizeof(OperatorId) + sizeof(double) + 1);
}

}  // namespace attache::symbolic
