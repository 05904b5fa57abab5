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
// Pairs tracked: those some operator separates (adds one atom, surely deletes the other); for
// every other pair the reachability of both atoms is taken as reachability of the pair, which
// keeps the test optimistic. An operator reaches pair {p, q} when it adds both, or adds p, does
// not surely delete q, and q can hold together with each of its preconditions (pair-wise). An
// operator is usable when its preconditions are reachable atom-wise and pair-wise. Negative,
// numeric and
// module conditions are ignored and conditional effects only add: every answer "dead end" is a
// proof that no plan exists from the state.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "planner/symbolic/heuristic.h"
#include "planner/symbolic/state.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

class PairReachability {
 public:
  /// Keeps a reference to `task`.
  explicit PairReachability(const GroundTask& task);

  /// False when the goal (its atoms and tracked goal pairs) cannot be reached from `state`.
  /// Not thread-safe (scratch).
  bool goal_reachable(const StateView& state);
  int num_pairs() const { return static_cast<int>(pair_atoms_.size()); }

 private:
  struct Op {
    std::int32_t pre_begin, pre_end;              ///< into atoms_
    std::int32_t add_begin, add_end;              ///< into atoms_
    std::int32_t pre_pairs_begin, pre_pairs_end;  ///< into pairs_: tracked pairs within pre
  };
  std::int32_t pair_id(AtomId p, AtomId q) const;  ///< -1 when not tracked
  /// Whether operator `o`, adding some atom p of the pair {p, q}, makes the pair hold together.
  bool reaches_pair(std::int32_t o, AtomId q) const;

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

  std::vector<char> atom_reached_;
  std::vector<char> pair_reached_;
  std::vector<char> op_applicable_;
};

/// `inner`'s estimate, but kInfinity for states whose goal PairReachability rules out. The pair
/// test runs only on states `inner` does not already call dead ends, and it costs several FF
/// evaluations on large tasks (transport p26: 0.75 ms against FF's 0.15 ms), so it is adaptive:
/// every state is checked during the first kDenseWindow evaluations and for kDenseWindow
/// evaluations after each state it pruned; otherwise only every kSampleEvery-th state. On tasks
/// without such dead ends that is ~1/kSampleEvery of the cost; where they exist the first one
/// found switches dense checking back on (deterministic: counts, not clocks).
class PairFilteredHeuristic final : public Heuristic {
 public:
  static constexpr std::int64_t kDenseWindow = 256;
  static constexpr std::int64_t kSampleEvery = 64;

  /// Keeps references to both.
  PairFilteredHeuristic(Heuristic& inner, PairReachability& pairs) : inner_(inner), pairs_(pairs) {}
  double evaluate(const StateView& state, std::vector<OperatorId>* preferred) override;
  const char* name() const override { return inner_.name(); }
  /// States the pair test turned into dead ends so far.
  std::int64_t pruned() const { return pruned_; }
  /// States the pair test ran on.
  std::int64_t checks() const { return checks_; }

 private:
  Heuristic& inner_;
  PairReachability& pairs_;
  std::int64_t evaluations_ = 0;  ///< finite estimates of inner_
  std::int64_t dense_until_ = kDenseWindow;
  std::int64_t checks_ = 0;
  std::int64_t pruned_ = 0;
};

}  // namespace attache::symbolic
