#pragma once
// Dead-end detection beyond the delete relaxation: reachability of atom pairs (the P^2 /
// Pi^C idea of Haslum 2009 and Keyder, Hoffmann & Haslum 2012, restricted to a few pairs).
//
// FF's relaxation misses dead ends where two atoms can each still be reached but never together:
// in crew planning a crew member who went to sleep before the day's medical conference can become
// available again only by moving to the next day (post_sleep adds (available ?c) and deletes
// (currentday ?c ?d)), so "available on day d" is gone for good, yet FF still counts the
// conference as one step. Tracking the pair {(available c), (currentday c d)} finds it.
//
// Pairs tracked: those some operator separates (adds one atom, surely deletes the other), closed
// under the pairs needed to decide them (up to a cap); for every other pair the reachability of
// both atoms is taken as reachability of the pair, which keeps the test optimistic. An operator
// reaches pair {p, q} when it adds both, or adds p, does not surely delete q, and q can hold
// together with each of its preconditions (pair-wise). An operator is usable when its preconditions
// are reachable atom-wise and pair-wise.
//
// Soundness (a "dead end" answer proves that no plan exists from the state) rests on every real
// application of an operator being covered by a transition that requires no more, adds no less
// and deletes no more than it does:
//  * negative, numeric and module conditions are not represented (taken as satisfiable);
//  * conditional effects: besides the unconditional transition, one transition per `when` group,
//    requiring the group's condition and adding the unconditional adds and every group's adds
//    (any subset of the groups may fire together); deletes are only the sure ones (deleted
//    unconditionally and re-added by no effect);
//  * durative actions (sequential semantics, one transition from the state the action starts in
//    to the state after its end): at-end and over-all conditions, and the conditions of at-end
//    `when` groups, hold in the state after the start effects, so those on atoms the start phase
//    may add (conditionally or not) are dropped; the rest held before the start.
// Checked on every reachable state of small STRIPS, conditional-effect and durative tasks in
// tests/planner/symbolic/test_pair_reachability.cpp. Tables larger than kMaxTableEntries are not
// built (the check then answers "reachable" for every state).

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "planner/symbolic/state.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

class PairReachability {
 public:
  /// The closure of the tracked pairs stops at this many pairs per atom of the task (on top of
  /// the separated pairs themselves): the check's cost grows with the pairs.
  static constexpr int kClosurePairsPerAtom = 4;

  /// Keeps a reference to `task`.
  explicit PairReachability(const GroundTask& task);

  /// False when the goal (its atoms and tracked goal pairs) cannot be reached from `state`.
  /// Not thread-safe (scratch).
  bool goal_reachable(const StateView& state);
  /// 0 when no pair is tracked or the tables would exceed kMaxTableEntries (check disabled).
  int num_pairs() const { return static_cast<int>(pair_atoms_.size()); }
  /// True when the construction stopped at kMaxTableEntries (num_pairs() is then 0).
  bool over_budget() const { return over_budget_; }
  /// Checks that stopped at the work budget (kSweepBudget sweeps over all operators and their
  /// pair supports) and answered "reachable".
  std::int64_t gave_up() const { return gave_up_; }

  /// Work budget of one check, in sweeps over every operator and pair support.
  static constexpr std::int64_t kSweepBudget = 24;
  /// Construction budget: transitions' atoms, tracked pairs and support records together
  /// (about 16 bytes each); beyond it the check is disabled rather than built.
  static constexpr std::size_t kMaxTableEntries = std::size_t{1} << 22;
  /// An operator with more conditional groups than this gets one transition adding all of its
  /// conditional adds under the unconditional preconditions instead of one per group (sound,
  /// coarser; keeps forall-when operators from costing groups x adds).
  static constexpr std::size_t kMaxGroupTransitions = 16;

 private:
  struct Op {
    std::int32_t pre_begin, pre_end;              ///< into atoms_
    std::int32_t add_begin, add_end;              ///< into atoms_
    std::int32_t pre_pairs_begin, pre_pairs_end;  ///< into pairs_: tracked pairs within pre
  };
  std::int32_t pair_id(AtomId p, AtomId q) const;  ///< -1 when not tracked
  /// Operator o reaches tracked pair `pair` = {p, other} (p one of its adds) when `free` (it adds
  /// both) or when `other` is reachable and every pair in needs (other with o's preconditions)
  /// is; operators that surely delete `other` get no record.
  struct Support {
    std::int32_t pair;
    AtomId other;
    std::int32_t needs_begin, needs_end;  ///< into support_needs_
    bool free;
  };

  const GroundTask& task_;
  std::vector<Op> ops_;
  std::vector<AtomId> atoms_;
  std::vector<std::int32_t> pairs_;
  std::vector<std::vector<AtomId>> surely_deleted_;  ///< per op, sorted
  std::unordered_map<std::uint64_t, std::int32_t> pair_index_;
  std::vector<std::pair<AtomId, AtomId>> pair_atoms_;
  /// CSR: atom -> tracked pairs containing it.
  std::vector<std::int32_t> pairs_of_begin_;
  std::vector<std::int32_t> pairs_of_;
  std::vector<std::int32_t> goal_pairs_;  ///< tracked pairs within the goal

  std::vector<std::int32_t> support_begin_;  ///< per op, into supports_
  std::vector<Support> supports_;
  std::vector<std::int32_t> support_needs_;
  std::int64_t work_budget_ = 0;
  std::int64_t gave_up_ = 0;
  bool over_budget_ = false;

  std::vector<char> atom_reached_;
  std::vector<char> pair_reached_;
  std::vector<char> op_applicable_;
};

}  // namespace attache::symbolic
