#include "planner/symbolic/ff_heuristic.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <type_traits>

#include "planner/symbolic/numeric_eval.h"

namespace attache::symbolic {

namespace {

// Dial's bucket queue is used while h_add values stay below this; beyond it (huge integral costs)
// the evaluation switches to the binary heap, like Fast Downward's adaptive queue.
constexpr std::size_t kMaxBuckets = std::size_t{1} << 16;
// CompactScratch sums stay below (kMaxCompactPreconditions + 1) * kMaxBuckets < 2^31.
constexpr std::int32_t kMaxCompactPreconditions = 1 << 14;

bool is_integral(double c) {
  return std::isfinite(c) && c >= 0 && std::floor(c) == c;
}

}  // namespace

double GoalCountHeuristic::evaluate(const StateView& state, std::vector<OperatorId>* preferred) {
  int count = 0;
  for (AtomId a : task_.goal_pos) count += !state.atom(a);
  for (AtomId a : task_.goal_neg) count += state.atom(a);
  if (!task_.goal_check.empty() && count == 0 &&
      !numeric_conditions_hold(task_.goal_check, state, 0.0, nullptr)) {
    count = 1;
  }
  return count;
}

FFHeuristic::FFHeuristic(const GroundTask& task, HeuristicCost cost_type, ModuleOracle* modules)
    : task_(task), cost_type_(cost_type), modules_(modules) {
  build();
}

int FFHeuristic::complement(AtomId a) {
  if (complement_of_[a] < 0) {
    complement_of_[a] = num_props_++;
    complemented_atoms_.push_back(a);
  }
  return complement_of_[a];
}

void FFHeuristic::build() {
  const int num_atoms = task_.num_atoms();
  num_props_ = num_atoms;
  complement_of_.assign(num_atoms, -1);
  // Complements exist only for atoms that some condition or the goal needs to be false.
  auto note_negative = [this](const std::vector<AtomId>& atoms) {
    for (AtomId a : atoms) complement(a);
  };
  for (const GroundOperator& op : task_.operators) {
    note_negative(op.pre_neg);
    note_negative(op.start.check.neg);
    note_negative(op.end.check.neg);
    for (const Phase* ph : {&op.start, &op.end}) {
      for (const EffectGroup& g : ph->conditional) {
        note_negative(g.condition.neg);
        for (const RuntimeCondition& alt : g.alternatives) note_negative(alt.neg);
      }
    }
  }
  note_negative(task_.goal_neg);

  // Costs after the transform.
  const int num_ops = task_.num_operators();
  static_cost_.assign(num_ops, 0.0);
  relaxed_check_.assign(num_ops, 0);
  for (OperatorId o = 0; o < num_ops; ++o) {
    const GroundOperator& op = task_.operators[o];
    double c = op.cost.is_constant() ? op.cost.constant_value() : std::nan("");
    if (std::isnan(c)) dynamic_ops_.push_back(o);
    switch (cost_type_) {
      case HeuristicCost::Normal:
        break;
      case HeuristicCost::One:
        c = 1.0;
        break;
      case HeuristicCost::PlusOne:
        c = c + 1.0;
        break;
    }
    if (op.artificial && cost_type_ != HeuristicCost::Normal) c = 0.0;
    static_cost_[o] = c;
    if (!std::isnan(c) && !is_integral(c)) integral_costs_ = false;
    if (modules_ != nullptr) {
      for (const RuntimeCondition* rc : {&op.start.check, &op.end.check}) {
        for (ModuleCallId m : rc->modules) {
          if (modules_->supports_relaxed(m)) relaxed_check_[o] = 1;
        }
      }
    }
  }
  if (cost_type_ != HeuristicCost::One && !dynamic_ops_.empty()) integral_costs_ = false;

  std::vector<std::int32_t> pre;
  std::vector<std::int32_t> effects;
  // One relaxed operator per (operator, effect condition): all its effects fire together, so
  // the precondition counters and triggers are shared instead of repeated per effect.
  std::vector<std::int32_t> eff_scratch;
  auto add_unary = [&](OperatorId o, const std::vector<std::int32_t>& base_pre,
                       const std::vector<std::int32_t>& extra,
                       const std::vector<std::int32_t>& effs) {
    Unary u;
    u.op = o;
    u.pre_begin = static_cast<std::int32_t>(pre_.size());
    for (std::int32_t p : base_pre) pre_.push_back(p);
    for (std::int32_t p : extra) {
      if (std::find(base_pre.begin(), base_pre.end(), p) == base_pre.end()) pre_.push_back(p);
    }
    u.pre_end = static_cast<std::int32_t>(pre_.size());
    u.eff_begin = static_cast<std::int32_t>(eff_.size());
    for (std::int32_t e : effs) {
      // Re-adding one of its own preconditions contributes nothing in the relaxation.
      if (std::find(pre_.begin() + u.pre_begin, pre_.end(), e) == pre_.end()) eff_.push_back(e);
    }
    u.eff_end = static_cast<std::int32_t>(eff_.size());
    if (u.eff_begin == u.eff_end) {
      pre_.resize(u.pre_begin);
      return;
    }
    unary_.push_back(u);
  };

  std::vector<std::int32_t> extra;
  for (OperatorId o = 0; o < num_ops; ++o) {
    const GroundOperator& op = task_.operators[o];
    pre.clear();
    for (AtomId a : op.pre_pos) pre.push_back(a);
    for (AtomId a : op.pre_neg) pre.push_back(complement_of_[a]);
    for (AtomId a : op.start.check.pos) pre.push_back(a);
    for (AtomId a : op.start.check.neg) pre.push_back(complement_of_[a]);
    const auto& sadd = op.start.unconditional.add;
    const auto& sdel = op.start.unconditional.del;
    for (AtomId a : op.end.check.pos) {
      if (std::find(sadd.begin(), sadd.end(), a) == sadd.end()) pre.push_back(a);
    }
    for (AtomId a : op.end.check.neg) {
      if (std::find(sdel.begin(), sdel.end(), a) == sdel.end()) pre.push_back(complement_of_[a]);
    }
    std::sort(pre.begin(), pre.end());
    pre.erase(std::unique(pre.begin(), pre.end()), pre.end());

    effects.clear();
    for (const Phase* ph : {&op.start, &op.end}) {
      for (AtomId a : ph->unconditional.add) effects.push_back(a);
      for (AtomId a : ph->unconditional.del) {
        if (complement_of_[a] >= 0) effects.push_back(complement_of_[a]);
      }
    }
    std::sort(effects.begin(), effects.end());
    effects.erase(std::unique(effects.begin(), effects.end()), effects.end());
    extra.clear();
    add_unary(o, pre, extra, effects);
    for (const Phase* ph : {&op.start, &op.end}) {
      for (const EffectGroup& g : ph->conditional) {
        // One relaxed operator per way the condition can hold.
        const std::size_t ways = std::max<std::size_t>(1, g.alternatives.size());
        for (std::size_t w = 0; w < ways; ++w) {
          extra.clear();
          for (AtomId a : g.condition.pos) extra.push_back(a);
          for (AtomId a : g.condition.neg) extra.push_back(complement_of_[a]);
          if (!g.alternatives.empty()) {
            for (AtomId a : g.alternatives[w].pos) extra.push_back(a);
            for (AtomId a : g.alternatives[w].neg) extra.push_back(complement_of_[a]);
          }
          eff_scratch.assign(g.add.begin(), g.add.end());
          for (AtomId a : g.del) {
            if (complement_of_[a] >= 0) eff_scratch.push_back(complement_of_[a]);
          }
          add_unary(o, pre, extra, eff_scratch);
        }
      }
    }
  }

  // Triggers (CSR).
  trigger_begin_.assign(num_props_ + 1, 0);
  for (const Unary& u : unary_) {
    for (std::int32_t i = u.pre_begin; i < u.pre_end; ++i) ++trigger_begin_[pre_[i] + 1];
  }
  for (int p = 0; p < num_props_; ++p) trigger_begin_[p + 1] += trigger_begin_[p];
  triggers_.assign(trigger_begin_.back(), 0);
  std::vector<std::int32_t> fill(trigger_begin_.begin(), trigger_begin_.end() - 1);
  for (std::int32_t k = 0; k < static_cast<std::int32_t>(unary_.size()); ++k) {
    const Unary& u = unary_[k];
    if (u.pre_begin == u.pre_end) no_pre_unary_.push_back(k);
    for (std::int32_t i = u.pre_begin; i < u.pre_end; ++i) triggers_[fill[pre_[i]]++] = k;
  }

  is_goal_.assign(num_props_, 0);
  for (AtomId a : task_.goal_pos) goals_.push_back(a);
  for (AtomId a : task_.goal_neg) goals_.push_back(complement_of_[a]);
  std::sort(goals_.begin(), goals_.end());
  goals_.erase(std::unique(goals_.begin(), goals_.end()), goals_.end());
  for (std::int32_t g : goals_) is_goal_[g] = 1;

  op_cost_.assign(num_ops, 0.0);
  prop_cost_.assign(num_props_, kInfinity);
  reached_by_.assign(num_props_, -1);
  unary_state_.assign(unary_.size(), {0.0, 0});
  initial_unary_.resize(unary_.size());
  for (std::int32_t k = 0; k < static_cast<std::int32_t>(unary_.size()); ++k) {
    const double c = static_cost_[unary_[k].op];
    initial_unary_[k] = {c, unary_[k].pre_end - unary_[k].pre_begin};
    if (std::isnan(c)) dynamic_unary_.push_back(k);
  }
  eff_begin_.resize(unary_.size() + 1);
  for (std::size_t k = 0; k < unary_.size(); ++k) {
    // Effects are stored in operator order, so k's end is k + 1's begin.
    assert(k == 0 || unary_[k].eff_begin == unary_[k - 1].eff_end);
    eff_begin_[k] = unary_[k].eff_begin;
  }
  eff_begin_.back() = static_cast<std::int32_t>(eff_.size());
  compact_ = integral_costs_ && dynamic_unary_.empty();
  for (const UnaryScratch& u : initial_unary_) {
    // A cost accumulates at most `unsatisfied` values below kMaxBuckets on top of its own.
    compact_ = compact_ && u.cost < static_cast<double>(kMaxBuckets) &&
               u.unsatisfied < kMaxCompactPreconditions;
  }
  if (compact_) {
    initial_compact_.resize(initial_unary_.size());
    for (std::size_t k = 0; k < initial_unary_.size(); ++k) {
      initial_compact_[k] = {static_cast<std::int32_t>(initial_unary_[k].cost),
                             initial_unary_[k].unsatisfied};
    }
    compact_state_ = initial_compact_;
  }
  for (char r : relaxed_check_) any_relaxed_check_ = any_relaxed_check_ || r != 0;
  marked_.assign(num_props_, 0);
  in_plan_.assign(num_ops, 0);
  relaxed_ok_.assign(num_ops, 0);
}

double FFHeuristic::operator_cost(OperatorId o, const StateView& state) {
  const GroundOperator& op = task_.operators[o];
  double duration = 0.0;
  if (op.durative) duration = symbolic::evaluate(op.duration, state, 0.0, modules_);
  if (!(duration < kInfinity)) return kInfinity;
  double c = symbolic::evaluate(op.cost, state, duration, modules_);
  if (std::isnan(c) || c < 0) c = 0.0;
  if (cost_type_ == HeuristicCost::PlusOne) c += 1.0;
  return c;
}

// The hot path (bucket queue) is small enough to inline into explore(); the switch to the heap
// is rare and stays out of line.
inline void FFHeuristic::push(std::int32_t prop, double cost, std::int32_t unary) {
  if (!(cost < prop_cost_[prop])) return;
  prop_cost_[prop] = cost;
  reached_by_[prop] = unary;
  if (use_buckets_) {
    const std::size_t b = static_cast<std::size_t>(cost);
    if (b < buckets_.size()) {
      buckets_[b].push_back(prop);
      if (b >= bucket_end_) bucket_end_ = b + 1;
      ++queued_;
      return;
    }
  }
  push_slow(prop, cost);
}

void FFHeuristic::push_slow(std::int32_t prop, double cost) {
  if (use_buckets_) {
    const std::size_t b = static_cast<std::size_t>(cost);
    if (b < kMaxBuckets) {
      buckets_.resize(b + 1);
      buckets_[b].push_back(prop);
      bucket_end_ = b + 1;
      ++queued_;
      return;
    }
    // Switch this evaluation to the heap, keeping the queued entries.
    use_buckets_ = false;
    for (std::size_t i = bucket_pos_; i < bucket_end_; ++i) {
      for (std::int32_t p : buckets_[i]) heap_.emplace_back(static_cast<double>(i), p);
      buckets_[i].clear();
    }
    std::make_heap(heap_.begin(), heap_.end(), std::greater<>());
    queued_ = 0;
  }
  heap_.emplace_back(cost, prop);
  std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
}

void FFHeuristic::explore(const StateView& state) {
  if (compact_) {
    if (explore_with(state, compact_state_, initial_compact_)) return;
    compact_ = false;  // values beyond kMaxBuckets: this task needs the double version
  }
  explore_with(state, unary_state_, initial_unary_);
}

template <class Scratch>
bool FFHeuristic::explore_with(const StateView& state, std::vector<Scratch>& scratch,
                               const std::vector<Scratch>& initial) {
  constexpr bool kCompact = std::is_same_v<Scratch, CompactScratch>;
  ++epoch_;
  std::fill(prop_cost_.begin(), prop_cost_.end(), kInfinity);
  use_buckets_ = integral_costs_;
  bucket_pos_ = 0;
  bucket_end_ = 0;
  queued_ = 0;
  heap_.clear();
  for (OperatorId o : dynamic_ops_) op_cost_[o] = operator_cost(o, state);
  // Copies of precomputed arrays: this runs once per evaluated state over every unary operator.
  std::copy(initial.begin(), initial.end(), scratch.begin());
  if constexpr (!kCompact) {
    for (std::int32_t k : dynamic_unary_) scratch[k].cost = op_cost_[unary_[k].op];
  }
  bool overflow = false;
  // Atoms true in the state, then complements of false atoms.
  const int atom_words = state.layout().atom_words;
  for (int w = 0; w < atom_words; ++w) {
    Word bits = state.data()[w];
    while (bits != 0) {
      const int b = __builtin_ctzll(bits);
      bits &= bits - 1;
      push(w * kBitsPerWord + b, 0.0, -1);
    }
  }
  for (AtomId a : complemented_atoms_) {
    if (!state.atom(a)) push(complement_of_[a], 0.0, -1);
  }
  // Raw pointers for the hot loops: through the vectors the compiler reloads each data pointer
  // after every store to the scratch arrays (~10 % of the exploration on transport).
  const std::int32_t* const eff_begin = eff_begin_.data();
  const std::int32_t* const eff = eff_.data();
  const std::int32_t* const trigger_begin = trigger_begin_.data();
  const std::int32_t* const triggers = triggers_.data();
  const char* const is_goal = is_goal_.data();
  Scratch* const sc = scratch.data();
  auto fire = [&](std::int32_t k) {
    if (any_relaxed_check_ && relaxed_check_[unary_[k].op]) {
      const OperatorId o = unary_[k].op;
      // Ask relaxed-capable modules once per operator and evaluation.
      if ((relaxed_ok_[o] >> 1) != epoch_) {
        bool ok = true;
        const GroundOperator& op = task_.operators[o];
        for (const RuntimeCondition* rc : {&op.start.check, &op.end.check}) {
          for (ModuleCallId m : rc->modules) {
            if (ok && modules_->supports_relaxed(m) &&
                !(modules_->evaluate(m, state, 1) < kInfinity))
              ok = false;
          }
        }
        relaxed_ok_[o] = (epoch_ << 1) | (ok ? 1u : 0u);
      }
      if (!(relaxed_ok_[o] & 1u)) return;
    }
    const double c = static_cast<double>(sc[k].cost);
    if constexpr (kCompact) {
      if (sc[k].cost >= static_cast<std::int32_t>(kMaxBuckets)) {
        overflow = true;
        return;
      }
    } else {
      if (!(c < kInfinity)) return;
    }
    const std::int32_t end = eff_begin[k + 1];
    for (std::int32_t i = eff_begin[k]; i < end; ++i) push(eff[i], c, k);
  };
  for (std::int32_t k : no_pre_unary_) fire(k);

  std::size_t goals_left = goals_.size();
  while (goals_left > 0 && !overflow) {
    std::int32_t prop;
    double cost;
    if (use_buckets_) {
      if (queued_ == 0) break;
      while (buckets_[bucket_pos_].empty()) ++bucket_pos_;
      prop = buckets_[bucket_pos_].back();
      buckets_[bucket_pos_].pop_back();
      --queued_;
      cost = static_cast<double>(bucket_pos_);
    } else {
      if (heap_.empty()) break;
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
      cost = heap_.back().first;
      prop = heap_.back().second;
      heap_.pop_back();
    }
    if (cost > prop_cost_[prop]) continue;  // stale entry
    if (is_goal[prop] && marked_[prop] != epoch_) {
      // marked_ doubles as "goal settled" during exploration; reset before extraction.
      marked_[prop] = epoch_;
      --goals_left;
      if (goals_left == 0) break;
    }
    const std::int32_t t_end = trigger_begin[prop + 1];
    for (std::int32_t t = trigger_begin[prop]; t < t_end; ++t) {
      const std::int32_t k = triggers[t];
      Scratch& u = sc[k];
      if constexpr (kCompact) {
        u.cost += static_cast<std::int32_t>(cost);
      } else {
        u.cost += cost;
      }
      if (--u.unsatisfied == 0) fire(k);
    }
  }
  // Leftover bucket entries must not leak into the next evaluation.
  if (use_buckets_) {
    // Only up to the highest bucket this evaluation used: buckets_ keeps the size of the
    // largest h_add value ever seen (up to kMaxBuckets), and clearing all of it every time cost
    // more than the exploration itself on tasks with large action costs.
    for (std::size_t i = bucket_pos_; i < bucket_end_; ++i) buckets_[i].clear();
  }
  return !overflow;
}

double FFHeuristic::evaluate(const StateView& state, std::vector<OperatorId>* preferred) {
  explore(state);
  double hadd = 0.0;
  relaxed_plan_.clear();
  for (std::int32_t g : goals_) {
    if (!(prop_cost_[g] < kInfinity)) {
      last_hadd_ = kInfinity;
      return kInfinity;
    }
    hadd += prop_cost_[g];
  }
  last_hadd_ = hadd;
  // Relaxed plan extraction; a fresh epoch separates "marked" from the goal bookkeeping above.
  ++epoch_;
  double h = 0.0;
  stack_.assign(goals_.begin(), goals_.end());
  while (!stack_.empty()) {
    const std::int32_t p = stack_.back();
    stack_.pop_back();
    if (marked_[p] == epoch_) continue;
    marked_[p] = epoch_;
    const std::int32_t k = reached_by_[p];
    if (k < 0) continue;
    const Unary& u = unary_[k];
    for (std::int32_t i = u.pre_begin; i < u.pre_end; ++i) {
      if (marked_[pre_[i]] != epoch_) stack_.push_back(pre_[i]);
    }
    if (in_plan_[u.op] == epoch_) continue;
    in_plan_[u.op] = epoch_;
    const OperatorId o = u.op;
    relaxed_plan_.push_back({prop_cost_[p], o});
    h += std::isnan(static_cost_[o]) ? op_cost_[o] : static_cost_[o];
    if (preferred != nullptr) {
      const GroundOperator& op = task_.operators[o];
      bool applicable = true;
      for (AtomId a : op.pre_pos) applicable = applicable && state.atom(a);
      for (AtomId a : op.pre_neg) applicable = applicable && !state.atom(a);
      if (applicable) preferred->push_back(o);
    }
  }
  return h;
}

}  // namespace attache::symbolic
