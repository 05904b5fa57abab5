#include "planner/symbolic/eager_search.h"

#include <algorithm>
#include <cassert>

namespace attache::symbolic {

namespace {

/// A lookahead of one operator only reaches a successor the expansion generates anyway.
constexpr std::size_t kMinLookaheadSteps = 2;
/// Lookahead states in a row from one expansion while each lowers the estimate.
constexpr int kMaxLookaheadChain = 64;

bool propositional_preconditions_hold(const GroundOperator& op, const StateView& state) {
  for (AtomId a : op.pre_pos) {
    if (!state.atom(a)) return false;
  }
  for (AtomId a : op.pre_neg) {
    if (state.atom(a)) return false;
  }
  return true;
}

}  // namespace

EagerSearch::EagerSearch(const GroundTask& task, const SuccessorGenerator& generator,
                         ModuleOracle* modules, const SearchLimits& limits,
                         EagerSearchOptions options)
    : SearchEngine(task, generator, modules, limits),
      options_(std::move(options)),
      greedy_(options_.weight < 0),
      lookahead_state_(&layout_) {
  assert(!options_.heuristics.empty());
  for (std::size_t i = 0; i < options_.heuristics.size(); ++i) {
    regular_list_.push_back(open_.add_list(false));
    preferred_list_.push_back(options_.preferred_operators ? open_.add_list(true) : -1);
  }
  if (options_.novelty_list && greedy_) novelty_list_ = open_.add_list(false);
  best_.assign(options_.heuristics.size(), kInfinity);
  preferred_mark_.assign(task.num_operators(), 0);
}

bool EagerSearch::evaluate(StateId id, const StateView& state) {
  const std::size_t n = options_.heuristics.size();
  if (h_.size() < (std::size_t(id) + 1) * n) h_.resize((std::size_t(id) + 1) * n);
  std::vector<OperatorId>* preferred = nullptr;
  if (options_.preferred_operators) {
    if (preferred_begin_.size() <= std::size_t(id)) {
      preferred_begin_.resize(std::size_t(id) + 1, 0);
      preferred_count_.resize(std::size_t(id) + 1, 0);
    }
    preferred_begin_[id] = preferred_pool_.size();
    preferred = &preferred_pool_;
  }
  ++stats_.evaluated;
  for (std::size_t i = 0; i < n; ++i) {
    ++stats_.heuristic_calls;
    const double h = options_.heuristics[i]->evaluate(state, preferred);
    h_[std::size_t(id) * n + i] = h;
    if (!(h < kInfinity)) {
      // A dead end is never expanded: drop what it collected.
      if (preferred != nullptr) preferred_pool_.resize(preferred_begin_[id]);
      return false;
    }
  }
  if (preferred != nullptr) {
    preferred_count_[id] =
        static_cast<std::uint32_t>(preferred_pool_.size() - preferred_begin_[id]);
  }
  return true;
}

void EagerSearch::note_progress(StateId id) {
  const std::size_t n = options_.heuristics.size();
  bool progress = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double h = h_[std::size_t(id) * n + i];
    if (h < best_[i]) {
      best_[i] = h;
      progress = true;
    }
  }
  if (progress) {
    note_h(best_[0]);
    if (options_.boost > 0) open_.boost(options_.boost);
  }
}

void EagerSearch::push(StateId id, bool preferred) {
  const std::size_t n = options_.heuristics.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double h = h_[std::size_t(id) * n + i];
    const BucketOpenList<Entry>::Key key =
        greedy_ ? BucketOpenList<Entry>::Key{h, 0.0}
                : BucketOpenList<Entry>::Key{g_[id] + options_.weight * h, h};
    open_.push(regular_list_[i], key, {id, g_[id]});
    if (preferred && preferred_list_[i] >= 0) open_.push(preferred_list_[i], key, {id, g_[id]});
  }
  if (novelty_list_ >= 0) {
    const double h0 = h_[std::size_t(id) * n];
    const double novelty = static_cast<double>(novelty_.novelty(registry_.view(id), h0));
    open_.push(novelty_list_, {novelty, h0}, {id, g_[id]});
  }
  note_progress(id);
}

bool EagerSearch::evaluate_and_queue(StateId id, bool preferred) {
  if (!evaluate(id, registry_.view(id))) {
    status_[id] = NodeStatus::DeadEnd;
    ++stats_.dead_ends;
    return false;
  }
  status_[id] = NodeStatus::Open;
  push(id, preferred);
  return true;
}

bool EagerSearch::deletes_precondition_of_others(OperatorId o, std::size_t self) const {
  const GroundOperator& op = task_.operators[o];
  auto readded = [&op](AtomId a) {
    for (const std::vector<AtomId>* adds :
         {&op.start.unconditional.add, &op.end.unconditional.add}) {
      if (std::find(adds->begin(), adds->end(), a) != adds->end()) return true;
    }
    return false;
  };
  for (const std::vector<AtomId>* dels : {&op.start.unconditional.del, &op.end.unconditional.del}) {
    for (AtomId d : *dels) {
      if (readded(d)) continue;  // e.g. a lock taken at the start and given back at the end
      for (std::size_t c : candidates_) {
        if (c == self) continue;
        const std::vector<AtomId>& pre = task_.operators[lookahead_plan_[c].op].pre_pos;
        if (std::binary_search(pre.begin(), pre.end(), d)) return true;
      }
    }
  }
  return false;
}

bool EagerSearch::lookahead_from(StateId id, SearchStatus* why) {
  const std::size_t n = options_.heuristics.size();
  for (int chain = 0; chain < kMaxLookaheadChain; ++chain) {
    const std::vector<RelaxedPlanStep>* plan = options_.heuristics[0]->relaxed_plan();
    if (plan == nullptr || plan->size() < kMinLookaheadSteps) return false;
    lookahead_plan_.assign(plan->begin(), plan->end());
    std::stable_sort(
        lookahead_plan_.begin(), lookahead_plan_.end(),
        [](const RelaxedPlanStep& a, const RelaxedPlanStep& b) { return a.cost < b.cost; });
    lookahead_state_.assign(registry_.view(id).data());
    std::vector<OperatorId> applied;
    double cost = 0.0;
    // Cheapest applicable operator first, again from the start after each application: an
    // operator the relaxed plan needs later often becomes applicable only then. An operator
    // that deletes a precondition of another applicable one of the plan waits while there is one
    // that does not (a truck loads what the plan loads here before it drives off).
    for (;;) {
      // Polled before every application, as the main loop does before every expansion: an
      // application may call modules, and a chain applies up to kMaxLookaheadChain relaxed plans.
      // The unfinished lookahead state is dropped.
      if (limit_reached(why)) return true;
      std::size_t pick = lookahead_plan_.size();
      std::size_t fallback = lookahead_plan_.size();
      candidates_.clear();
      for (std::size_t i = 0; i < lookahead_plan_.size(); ++i) {
        const GroundOperator& op = task_.operators[lookahead_plan_[i].op];
        if (!op.artificial && propositional_preconditions_hold(op, lookahead_state_.view())) {
          candidates_.push_back(i);
        }
      }
      for (std::size_t i : candidates_) {
        if (!deletes_precondition_of_others(lookahead_plan_[i].op, i)) {
          pick = i;
          break;
        }
        if (fallback == lookahead_plan_.size()) fallback = i;
      }
      if (pick == lookahead_plan_.size()) pick = fallback;
      if (pick == lookahead_plan_.size()) break;
      const OperatorId o = lookahead_plan_[pick].op;
      AppliedStep step;
      const bool ok = applier_.apply(task_.operators[o], lookahead_state_.view(), scratch_, &step);
      // Applied or refused by its runtime conditions (a module saying no): either way it is not
      // tried again, so a refused module call is not repeated in every later state.
      lookahead_plan_.erase(lookahead_plan_.begin() + static_cast<std::ptrdiff_t>(pick));
      if (!ok) {
        ++stats_.rejected_by_conditions;
        continue;
      }
      lookahead_state_.assign(scratch_.data());
      applied.push_back(o);
      cost += step.cost;
    }
    if (applied.size() < kMinLookaheadSteps) return false;
    const auto [sid, is_new] = register_state(lookahead_state_.data());
    if (!is_new) return false;
    parent_[sid] = id;
    creating_op_[sid] = applied.back();
    g_[sid] = g_[id] + cost;
    ++stats_.generated;
    ++stats_.lookahead_states;
    stats_.lookahead_steps += static_cast<std::int64_t>(applied.size());
    macro_ops_.emplace(sid, std::move(applied));
    if (!evaluate_and_queue(sid, true)) return false;
    if (is_goal(registry_.view(sid))) return false;  // popped first from the preferred lists
    if (!(h_[std::size_t(sid) * n] < h_[std::size_t(id) * n])) return false;
    id = sid;
  }
  return false;
}

SearchStatus EagerSearch::search() {
  StateBuffer init = make_initial_state(task_, &layout_);
  const StateId root = register_state(init.data()).first;
  if (!evaluate(root, registry_.view(root))) {
    ++stats_.dead_ends;
    return SearchStatus::Unsolvable;
  }
  stats_.initial_h = h_[0];
  status_[root] = NodeStatus::Open;
  push(root, false);
  SearchStatus why;
  if (options_.lookahead && greedy_ && lookahead_from(root, &why)) return why;

  while (!open_.empty()) {
    if (limit_reached(&why)) return why;
    const Entry e = open_.pop();
    if (e.g > g_[e.id] || status_[e.id] == NodeStatus::Closed) continue;  // stale or done
    status_[e.id] = NodeStatus::Closed;
    const StateView s = registry_.view(e.id);
    if (std::size_t(e.id) < deferred_.size() && deferred_[e.id]) {
      deferred_[e.id] = 0;
      if (!evaluate(e.id, s)) {
        status_[e.id] = NodeStatus::DeadEnd;
        ++stats_.dead_ends;
        continue;
      }
      // Progress is counted (and boosts the preferred lists, as push() and lazy search do) once
      // the state's own h is known. It is expanded now, not queued again, so its atoms stay in
      // the novelty partition of the parent's h it was queued and ranked under: a later state
      // with this state's h may count as novel for an atom it shares with it. Recording the
      // atoms under its own h too was not what transport p27 was measured with (docs/pddl.md).
      note_progress(e.id);
      if (options_.lookahead && greedy_ && lookahead_from(e.id, &why)) return why;
    }
    if (is_goal(s)) {
      set_solution(e.id);
      return SearchStatus::Solved;
    }
    ++stats_.expanded;
    ++mark_epoch_;
    if (options_.preferred_operators) {
      const OperatorId* first = preferred_pool_.data() + preferred_begin_[e.id];
      for (std::uint32_t i = 0; i < preferred_count_[e.id]; ++i) {
        preferred_mark_[first[i]] = mark_epoch_;
      }
    }
    const bool defer = options_.defer_non_preferred && greedy_ && options_.preferred_operators &&
                       preferred_count_[e.id] > 0;
    applicable_operators(s, ops_);
    for (OperatorId o : ops_) {
      AppliedStep step;
      if (!applier_.apply(task_.operators[o], s, scratch_, &step)) {
        ++stats_.rejected_by_conditions;
        continue;
      }
      ++stats_.generated;
      const auto [sid, is_new] = register_state(scratch_.data());
      const double g = g_[e.id] + step.cost;
      const bool pref = preferred_mark_[o] == mark_epoch_;
      if (is_new) {
        parent_[sid] = e.id;
        creating_op_[sid] = o;
        g_[sid] = g;
        if (defer && (!pref || options_.defer_preferred)) {
          const std::size_t n = options_.heuristics.size();
          if (h_.size() < (std::size_t(sid) + 1) * n) h_.resize((std::size_t(sid) + 1) * n);
          for (std::size_t i = 0; i < n; ++i)
            h_[std::size_t(sid) * n + i] = h_[std::size_t(e.id) * n + i];
          if (deferred_.size() <= std::size_t(sid)) deferred_.resize(std::size_t(sid) + 1, 0);
          deferred_[sid] = 1;
          ++stats_.deferred;
          status_[sid] = NodeStatus::Open;
          push(sid, pref);
          continue;
        }
        evaluate_and_queue(sid, pref);
      } else if (!greedy_ && status_[sid] != NodeStatus::DeadEnd && g < g_[sid]) {
        if (status_[sid] == NodeStatus::Closed) ++stats_.reopened;
        parent_[sid] = e.id;
        creating_op_[sid] = o;
        g_[sid] = g;
        status_[sid] = NodeStatus::Open;
        push(sid, pref);
      }
    }
  }
  return SearchStatus::Unsolvable;
}

}  // namespace attache::symbolic
