#pragma once
// The FF heuristic with the pair-reachability dead-end check on top (the portfolio's heuristic,
// PlannerOptions::pair_dead_end_check): planner/symbolic/pair_reachability.h decides, this class
// decides when to ask.

#include <cstdint>
#include <memory>
#include <vector>

#include "planner/symbolic/heuristic.h"
#include "planner/symbolic/pair_reachability.h"
#include "planner/symbolic/state.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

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
  /// The inner heuristic's relaxed plan: the pair test only turns values into dead ends.
  const std::vector<RelaxedPlanStep>* relaxed_plan() const override {
    return inner_.relaxed_plan();
  }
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
