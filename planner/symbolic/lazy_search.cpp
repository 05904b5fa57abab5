#include "planner/symbolic/lazy_search.h"

#include <cassert>

namespace attache::symbolic {

LazySearch::LazySearch(const GroundTask& task, const SuccessorGenerator& generator,
                       ModuleOracle* modules, const SearchLimits& limits, LazySearchOptions options)
    : SearchEngine(task, generator, modules, limits), options_(std::move(options)) {
  assert(!options_.heuristics.empty());
  for (std::size_t i = 0; i < options_.heuristics.size(); ++i) {
    regular_list_.push_back(open_.add_list(false));
    preferred_list_.push_back(options_.preferred_operators ? open_.add_list(true) : -1);
  }
  h_.assign(options_.heuristics.size(), 0.0);
  best_.assign(options_.heuristics.size(), kInfinity);
  preferred_mark_.assign(task.num_operators(), 0);
  active_ = options_.heuristics.size();
  retire_checked_ = active_ < 2 || options_.retire_check_evaluations <= 0;
}

void LazySearch::maybe_retire_secondary() {
  if (retire_checked_ || stats_.evaluated < options_.retire_check_evaluations) return;
  retire_checked_ = true;
  const double fraction =
      static_cast<double>(stats_.dead_ends) / static_cast<double>(stats_.evaluated);
  if (!(fraction > options_.retire_dead_end_fraction)) return;
  for (std::size_t i = 1; i < active_; ++i) {
    open_.retire(regular_list_[i]);
    if (preferred_list_[i] >= 0) open_.retire(preferred_list_[i]);
  }
  active_ = 1;
  stats_.retired_heuristics = static_cast<std::int64_t>(options_.heuristics.size() - 1);
}

bool LazySearch::evaluate(const StateView& state) {
  ++stats_.evaluated;
  ++mark_epoch_;
  preferred_.clear();
  for (std::size_t i = 0; i < active_; ++i) {
    ++stats_.heuristic_calls;
    h_[i] = options_.heuristics[i]->evaluate(state,
                                             options_.preferred_operators ? &preferred_ : nullptr);
    if (!(h_[i] < kInfinity)) return false;
  }
  for (OperatorId o : preferred_) preferred_mark_[o] = mark_epoch_;
  return true;
}

void LazySearch::expand(StateId id, const StateView& state) {
  ++stats_.expanded;
  applicable_operators(state, ops_);
  for (OperatorId o : ops_) {
    const Entry e{id, o};
    const bool pref = preferred_mark_[o] == mark_epoch_;
    for (std::size_t i = 0; i < active_; ++i) {
      open_.push(regular_list_[i], {h_[i], 0.0}, e);
      if (pref && preferred_list_[i] >= 0) open_.push(preferred_list_[i], {h_[i], 0.0}, e);
    }
    ++stats_.generated;
  }
}

SearchStatus LazySearch::search() {
  StateBuffer init = make_initial_state(task_, &layout_);
  const StateId root = register_state(init.data()).first;
  {
    const StateView s = registry_.view(root);
    if (!evaluate(s)) {
      ++stats_.dead_ends;
      return SearchStatus::Unsolvable;
    }
    stats_.initial_h = h_[0];
    status_[root] = NodeStatus::Closed;
    if (is_goal(s)) {
      set_solution(root);
      return SearchStatus::Solved;
    }
    for (std::size_t i = 0; i < h_.size(); ++i) best_[i] = h_[i];
    note_h(h_[0]);
    open_.boost(options_.boost);
    expand(root, s);
  }
  SearchStatus why;
  while (!open_.empty()) {
    if (limit_reached(&why)) return why;
    const Entry e = open_.pop();
    AppliedStep step;
    if (!applier_.apply(task_.operators[e.op], registry_.view(e.parent), scratch_, &step)) {
      ++stats_.rejected_by_conditions;
      continue;
    }
    const auto [id, is_new] = register_state(scratch_.data());
    if (!is_new) continue;  // already evaluated via another path: no reopening (greedy)
    parent_[id] = e.parent;
    creating_op_[id] = e.op;
    g_[id] = g_[e.parent] + step.cost;
    const StateView s = registry_.view(id);
    const bool alive = evaluate(s);
    if (!alive) {
      status_[id] = NodeStatus::DeadEnd;
      ++stats_.dead_ends;
    }
    maybe_retire_secondary();
    if (!alive) continue;
    status_[id] = NodeStatus::Closed;
    if (is_goal(s)) {
      set_solution(id);
      return SearchStatus::Solved;
    }
    bool progress = false;
    for (std::size_t i = 0; i < active_; ++i) {
      if (h_[i] < best_[i]) {
        best_[i] = h_[i];
        progress = true;
      }
    }
    if (progress) {
      note_h(h_[0]);
      open_.boost(options_.boost);
    }
    expand(id, s);
  }
  return SearchStatus::Unsolvable;
}

}  // namespace attache::symbolic
