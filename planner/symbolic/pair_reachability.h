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
// are reachable atom-wise and pair-wise. Negative, numeric and module conditions are ignored and
// conditional effects only add: every answer "dead end" is a proof that no plan exists from the
// state.

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "planner/symbolic/heuristic.h"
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
  int num_pairs() const { return static_cast<int>(pair_atoms_.size()); }
  /// Checks that stopped at the work budget (kSweepBudget sweeps over all operators and their
  /// pair supports) and answered "reachable".
  std::int64_t gave_up() const { return gave_up_; }

  /// Work budget of one check, in sweeps over every operator and pair support.
  static constexpr std::int64_t kSweepBudget = 24;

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

  std::vector<char> atom_reached_;
  std::vector<char> pair_reached_;
  std::vector<char> op_applicable_;
};

/// `inner`'s estimate, but kInfinity for states whose goal PairReachability rules out. The pair
/// test costs several FF evaluations on large tasks, so it is gated and adaptive: it stays off
/// until `inner` has recognised a first dead end (tasks whose delete relaxation never sees one —
/// most IPC domains, transport — pay nothing; where FF finds some, as in crew planning, it misses
/// others); then every state is checked during kDenseWindow evaluations, and again for
/// kDenseWindow evaluations after each state it pruned, otherwise only every kSampleEvery-th
/// state. Deterministic (counts, not clocks). Runs only on states `inner` does not reject.
class PairFilteredHeuristic final : public Heuristic {
 public:
  static constexpr std::int64_t kDenseWindow = 256;
  static constexpr std::int64_t kSampleEvery = 64;

  /// Keeps references to both. The pair tables are built when the check is armed, so tasks
  /// without recognised dead ends never pay for them (visitall problem30: 0.4 s).
  PairFilteredHeuristic(Heuristic& inner, const GroundTask& task) : inner_(inner), task_(task) {}
  double evaluate(const StateView& state, std::vector<OperatorId>* preferred) override;
  const char* name() const override { return inner_.name(); }
  /// States the pair test turned into dead ends so far.
  std::int64_t pruned() const { return pruned_; }
  /// States the pair test ran on.
  std::int64_t checks() const { return checks_; }

 private:
  Heuristic& inner_;
  const GroundTask& task_;
  std::unique_ptr<PairReachability> pairs_;  ///< built when armed
  bool armed_ = false;                       ///< inner_ has reported a dead end
  std::int64_t evaluations_ = 0;             ///< finite estimates of inner_ since armed_
  std::int64_t dense_until_ = 0;
  std::int64_t checks_ = 0;
  std::int64_t pruned_ = 0;
};

}  // namespace attache::symbolic
