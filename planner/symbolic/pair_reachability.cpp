#include "planner/symbolic/pair_reachability.h"

#include <algorithm>

namespace attache::symbolic {

namespace {

std::uint64_t pair_key(AtomId p, AtomId q) {
  if (p > q) std::swap(p, q);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(p)) << 32) |
         static_cast<std::uint32_t>(q);
}

void sort_unique(std::vector<AtomId>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

bool contains(const std::vector<AtomId>& sorted, AtomId a) {
  return std::binary_search(sorted.begin(), sorted.end(), a);
}

}  // namespace

PairReachability::PairReachability(const GroundTask& task) : task_(task) {
  // Operators as sequential state transitions: preconditions, net adds, sure deletes.
  struct Raw {
    std::vector<AtomId> pre, add, del;
  };
  std::vector<Raw> raw;
  for (const GroundOperator& op : task.operators) {
    Raw base;
    // Everything the start phase may add, conditionally or not: conditions evaluated after the
    // start (at end, over all, at-end `when` conditions) on these atoms may hold only because of
    // the start, so they are not required before the operator (dropping a condition is sound).
    std::vector<AtomId> start_may_add = op.start.unconditional.add;
    for (const EffectGroup& g : op.start.conditional)
      start_may_add.insert(start_may_add.end(), g.add.begin(), g.add.end());
    sort_unique(start_may_add);
    // Conditions taken as preconditions of the transition: atoms that must hold in the state the
    // operator is applied in. Negative, numeric and module conditions are not represented, i.e.
    // taken as satisfiable.
    auto require = [&](std::vector<AtomId>& pre, const std::vector<AtomId>& atoms,
                       bool after_start) {
      for (AtomId a : atoms) {
        if (!after_start || !contains(start_may_add, a)) pre.push_back(a);
      }
    };
    base.pre.assign(op.pre_pos.begin(), op.pre_pos.end());
    require(base.pre, op.start.check.pos, false);
    require(base.pre, op.end.check.pos, op.durative);
    sort_unique(base.pre);
    std::vector<AtomId> sadd = op.start.unconditional.add, sdel = op.start.unconditional.del;
    std::vector<AtomId> eadd = op.end.unconditional.add, edel = op.end.unconditional.del;
    sort_unique(sadd);
    sort_unique(sdel);
    sort_unique(eadd);
    sort_unique(edel);
    base.add = eadd;
    for (AtomId a : sadd) {
      if (!contains(edel, a)) base.add.push_back(a);
    }
    sort_unique(base.add);
    std::vector<AtomId> cond_add;
    for (const Phase* ph : {&op.start, &op.end}) {
      for (const EffectGroup& g : ph->conditional)
        cond_add.insert(cond_add.end(), g.add.begin(), g.add.end());
    }
    sort_unique(cond_add);
    // Surely deleted: gone after the operator whatever its conditional effects do.
    auto surely = [&](AtomId x) { return !contains(eadd, x) && !contains(cond_add, x); };
    for (AtomId x : edel) {
      if (surely(x)) base.del.push_back(x);
    }
    for (AtomId x : sdel) {
      if (!contains(sadd, x) && surely(x)) base.del.push_back(x);
    }
    sort_unique(base.del);
    // One transition per conditional group g, applicable under base.pre plus g's condition. The
    // real effect, when g fires, adds base.add, g.add and whatever other groups fire too; the
    // transition adds base.add and every group's adds, so it adds at least as much as any real
    // application in which g fires (an over-approximated add only makes more pairs reachable,
    // a missing one could prune a solvable state), and it deletes only base.del, which every
    // application deletes. With no group firing, the base transition covers the application.
    std::vector<AtomId> all_add = base.add;
    all_add.insert(all_add.end(), cond_add.begin(), cond_add.end());
    sort_unique(all_add);
    std::size_t adding_groups = 0;
    for (const Phase* ph : {&op.start, &op.end}) {
      for (const EffectGroup& g : ph->conditional) adding_groups += !g.add.empty();
    }
    if (adding_groups > kMaxGroupTransitions) {
      // One coarser transition for all groups: no condition required, every add.
      Raw c;
      c.pre = base.pre;
      c.add = all_add;
      c.del = base.del;
      raw.push_back(std::move(c));
      adding_groups = 0;
    }
    for (const Phase* ph : {&op.start, &op.end}) {
      if (adding_groups == 0) break;
      for (const EffectGroup& g : ph->conditional) {
        if (g.add.empty()) continue;  // adds nothing beyond the base transition
        Raw c;
        c.pre = base.pre;
        // End-phase conditions are evaluated after the start effects unless `(at start c)`.
        const bool after_start = op.durative && ph == &op.end && !g.condition_at_start;
        require(c.pre, g.condition.pos, after_start);
        sort_unique(c.pre);
        c.add = all_add;
        c.del = base.del;
        raw.push_back(std::move(c));
      }
    }
    if (!base.add.empty() || !base.del.empty()) raw.push_back(std::move(base));
  }

  std::size_t entries = 0;
  for (const Raw& r : raw) entries += r.pre.size() + r.add.size() + r.del.size();
  // Over the construction budget: no pairs, so every check answers "reachable" (sound).
  auto give_up_building = [&] {
    over_budget_ = true;
    pair_index_.clear();
    pair_atoms_.clear();
    ops_.clear();
    atoms_.clear();
    pairs_.clear();
    surely_deleted_.clear();
    goal_pairs_.clear();
    supports_.clear();
    support_needs_.clear();
  };
  if (entries > kMaxTableEntries) {
    give_up_building();
    return;
  }

  // Tracked pairs: those some operator separates (adds one, surely deletes the other), then
  // closed breadth-first under what deciding them needs: an operator that adds p and keeps q
  // reaches {p, q} only if q can hold with each of its preconditions r, so {q, r} is tracked too
  // (crew planning: {(available c), (currentday c d1)} needs {(currentday c d1),
  // (currentday c d3)}, which no single operator separates). Any untracked pair counts as
  // reachable when both its atoms are, so stopping the closure at the cap stays sound.
  auto track = [&](AtomId a, AtomId b) {
    const std::uint64_t k = pair_key(a, b);
    if (a == b || pair_index_.count(k)) return false;
    pair_index_.emplace(k, static_cast<std::int32_t>(pair_atoms_.size()));
    pair_atoms_.emplace_back(std::min(a, b), std::max(a, b));
    return true;
  };
  for (const Raw& r : raw) {
    for (AtomId a : r.add) {
      for (AtomId d : r.del) track(a, d);
    }
    if (entries + pair_atoms_.size() > kMaxTableEntries) {
      give_up_building();
      return;
    }
  }
  const int num_atoms = task.num_atoms();
  const std::size_t cap =
      std::max(pair_atoms_.size(), static_cast<std::size_t>(kClosurePairsPerAtom) * num_atoms);
  std::vector<std::vector<std::int32_t>> adders(num_atoms);
  for (std::int32_t o = 0; o < static_cast<std::int32_t>(raw.size()); ++o) {
    for (AtomId a : raw[o].add) adders[a].push_back(o);
  }
  for (std::size_t next = 0; next < pair_atoms_.size() && pair_atoms_.size() < cap; ++next) {
    const auto [x, y] = pair_atoms_[next];
    for (const auto& [p, q] : {std::make_pair(x, y), std::make_pair(y, x)}) {
      for (std::int32_t o : adders[p]) {
        const Raw& r = raw[o];
        if (contains(r.add, q) || contains(r.del, q)) continue;
        for (AtomId pre : r.pre) {
          if (pair_atoms_.size() >= cap) break;
          track(q, pre);
        }
      }
    }
  }
  std::vector<AtomId> goal(task.goal_pos.begin(), task.goal_pos.end());
  sort_unique(goal);
  for (std::size_t i = 0; i < goal.size(); ++i) {
    for (std::size_t j = i + 1; j < goal.size(); ++j) {
      const std::int32_t id = pair_id(goal[i], goal[j]);
      if (id >= 0) goal_pairs_.push_back(id);
    }
  }

  for (const Raw& r : raw) {
    Op op;
    op.pre_begin = static_cast<std::int32_t>(atoms_.size());
    atoms_.insert(atoms_.end(), r.pre.begin(), r.pre.end());
    op.pre_end = static_cast<std::int32_t>(atoms_.size());
    op.add_begin = op.pre_end;
    atoms_.insert(atoms_.end(), r.add.begin(), r.add.end());
    op.add_end = static_cast<std::int32_t>(atoms_.size());
    op.pre_pairs_begin = static_cast<std::int32_t>(pairs_.size());
    for (std::size_t i = 0; i < r.pre.size(); ++i) {
      for (std::size_t j = i + 1; j < r.pre.size(); ++j) {
        const std::int32_t id = pair_id(r.pre[i], r.pre[j]);
        if (id >= 0) pairs_.push_back(id);
      }
    }
    op.pre_pairs_end = static_cast<std::int32_t>(pairs_.size());
    ops_.push_back(op);
    surely_deleted_.push_back(r.del);
  }

  const int n = task.num_atoms();
  pairs_of_begin_.assign(n + 1, 0);
  for (const auto& [p, q] : pair_atoms_) {
    ++pairs_of_begin_[p + 1];
    ++pairs_of_begin_[q + 1];
  }
  for (int a = 0; a < n; ++a) pairs_of_begin_[a + 1] += pairs_of_begin_[a];
  pairs_of_.assign(pairs_of_begin_.back(), 0);
  std::vector<std::int32_t> fill(pairs_of_begin_.begin(), pairs_of_begin_.end() - 1);
  for (std::int32_t id = 0; id < static_cast<std::int32_t>(pair_atoms_.size()); ++id) {
    pairs_of_[fill[pair_atoms_[id].first]++] = id;
    pairs_of_[fill[pair_atoms_[id].second]++] = id;
  }
  // Support records: for each operator, each tracked pair {p, q} with p among its adds, what
  // reaching the pair through it needs — precomputed so a check does no hash lookups.
  support_begin_.assign(ops_.size() + 1, 0);
  for (std::int32_t o = 0; o < static_cast<std::int32_t>(ops_.size()); ++o) {
    const Op& op = ops_[o];
    for (std::int32_t i = op.add_begin; i < op.add_end; ++i) {
      const AtomId p = atoms_[i];
      for (std::int32_t k = pairs_of_begin_[p]; k < pairs_of_begin_[p + 1]; ++k) {
        const std::int32_t id = pairs_of_[k];
        const AtomId q =
            pair_atoms_[id].first == p ? pair_atoms_[id].second : pair_atoms_[id].first;
        Support sup{id, q, static_cast<std::int32_t>(support_needs_.size()), 0, false};
        bool adds_q = false;
        for (std::int32_t j = op.add_begin; j < op.add_end; ++j) adds_q = adds_q || atoms_[j] == q;
        if (adds_q) {
          sup.free = true;
        } else if (contains(surely_deleted_[o], q)) {
          continue;  // this operator never reaches the pair
        } else {
          for (std::int32_t j = op.pre_begin; j < op.pre_end; ++j) {
            const std::int32_t need = pair_id(q, atoms_[j]);
            if (need >= 0) support_needs_.push_back(need);
          }
        }
        sup.needs_end = static_cast<std::int32_t>(support_needs_.size());
        supports_.push_back(sup);
      }
    }
    support_begin_[o + 1] = static_cast<std::int32_t>(supports_.size());
    if (entries + pair_atoms_.size() + supports_.size() + support_needs_.size() >
        kMaxTableEntries) {
      give_up_building();
      return;
    }
  }
  work_budget_ = kSweepBudget * static_cast<std::int64_t>(ops_.size() + supports_.size());
  atom_reached_.assign(n, 0);
  pair_reached_.assign(pair_atoms_.size(), 0);
  op_applicable_.assign(ops_.size(), 0);
}

std::int32_t PairReachability::pair_id(AtomId p, AtomId q) const {
  if (p == q) return -1;
  const auto it = pair_index_.find(pair_key(p, q));
  return it == pair_index_.end() ? -1 : it->second;
}

bool PairReachability::goal_reachable(const StateView& state) {
  if (pair_atoms_.empty()) return true;  // nothing beyond FF's relaxation to check
  const int n = task_.num_atoms();
  for (int a = 0; a < n; ++a) atom_reached_[a] = state.atom(a) ? 1 : 0;
  for (std::size_t id = 0; id < pair_atoms_.size(); ++id) {
    pair_reached_[id] =
        atom_reached_[pair_atoms_[id].first] && atom_reached_[pair_atoms_[id].second];
  }
  std::fill(op_applicable_.begin(), op_applicable_.end(), 0);
  auto goal_done = [&] {
    for (AtomId g : task_.goal_pos) {
      if (!atom_reached_[g]) return false;
    }
    for (std::int32_t id : goal_pairs_) {
      if (!pair_reached_[id]) return false;
    }
    return true;
  };
  bool changed = true;
  std::int64_t work = 0;
  while (changed) {
    if (goal_done()) return true;
    changed = false;
    for (std::int32_t o = 0; o < static_cast<std::int32_t>(ops_.size()); ++o) {
      const Op& op = ops_[o];
      if (!op_applicable_[o]) {
        bool ok = true;
        for (std::int32_t i = op.pre_begin; ok && i < op.pre_end; ++i)
          ok = atom_reached_[atoms_[i]];
        for (std::int32_t i = op.pre_pairs_begin; ok && i < op.pre_pairs_end; ++i)
          ok = pair_reached_[pairs_[i]];
        if (!ok) continue;
        op_applicable_[o] = 1;
        changed = true;
        for (std::int32_t i = op.add_begin; i < op.add_end; ++i) atom_reached_[atoms_[i]] = 1;
      }
      for (std::int32_t k = support_begin_[o]; k < support_begin_[o + 1]; ++k) {
        const Support& sup = supports_[k];
        if (pair_reached_[sup.pair]) continue;
        bool ok = sup.free || atom_reached_[sup.other];
        for (std::int32_t j = sup.needs_begin; ok && j < sup.needs_end; ++j)
          ok = pair_reached_[support_needs_[j]];
        if (ok) {
          pair_reached_[sup.pair] = 1;
          changed = true;
        }
      }
      work += 1 + support_begin_[o + 1] - support_begin_[o];
    }
    // Give up (answer "reachable", which is always safe) rather than spend more than a bounded
    // number of sweeps' worth of work on one state.
    if (work > work_budget_) {
      ++gave_up_;
      return true;
    }
  }
  return goal_done();
}

}  // namespace attache::symbolic
