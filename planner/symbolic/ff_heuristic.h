#pragma once
// The FF heuristic (Hoffmann & Nebel 2001) as Fast Downward computes it: h_add best supporters in
// the delete relaxation, then a relaxed plan extracted backwards from the goals; its cost (each
// operator counted once) is the estimate, and its operators applicable in the state are the
// preferred operators.
//
// Relaxation details:
//  * Negative conditions (preconditions, effect conditions, goals) use complement propositions
//    "not p", true where p is false and reached by operators that delete p — what the SAS+ encoding
//    of a binary variable gives Fast Downward.
//  * Durative operators contribute the adds of both phases; their over-all/at-end atoms that no
//    start effect provides are preconditions.
//  * Numeric conditions are assumed to hold. Module conditions are assumed to hold unless the
//    module supports relaxed evaluation: it is then asked (relaxed = 1) in the evaluated state.

#include <cstdint>
#include <vector>

#include "planner/symbolic/heuristic.h"
#include "planner/symbolic/module_oracle.h"

namespace attache::symbolic {

/// How operator costs enter the heuristic (Fast Downward's cost_type).
enum class HeuristicCost {
  Normal,   ///< the task's costs (0-cost operators stay free)
  One,      ///< unit costs
  PlusOne,  ///< cost + 1: keeps zero-cost operators from making plateaus (LAMA's choice)
};

class FFHeuristic final : public Heuristic {
 public:
  /// `modules` may be null (then every module condition is assumed to hold and dynamic costs
  /// must not use modules). Keeps references to `task`.
  FFHeuristic(const GroundTask& task, HeuristicCost cost_type, ModuleOracle* modules);

  double evaluate(const StateView& state, std::vector<OperatorId>* preferred) override;
  const char* name() const override { return "ff"; }
  /// The relaxed plan of the last finite evaluation (every operator once).
  const std::vector<RelaxedPlanStep>* relaxed_plan() const override { return &relaxed_plan_; }

  /// h_add value of the last evaluate() call (sum of the goals' h_add costs); for tests.
  double last_hadd() const { return last_hadd_; }
  int num_propositions() const { return num_props_; }
  int num_unary_operators() const { return static_cast<int>(unary_.size()); }

 private:
  struct Unary {
    OperatorId op;
    std::int32_t pre_begin;
    std::int32_t pre_end;
    std::int32_t eff_begin;  ///< into eff_
    std::int32_t eff_end;
  };

  void build();
  int complement(AtomId a);
  double operator_cost(OperatorId op, const StateView& state);
  void explore(const StateView& state);
  /// One h_add exploration with per-operator scratch of type Scratch (UnaryScratch or
  /// CompactScratch). Returns false, with the result unusable, only when a CompactScratch
  /// exploration meets a value too large for it.
  template <class Scratch>
  bool explore_with(const StateView& state, std::vector<Scratch>& scratch,
                    const std::vector<Scratch>& initial);
  void push(std::int32_t prop, double cost, std::int32_t unary);
  void push_slow(std::int32_t prop, double cost);

  const GroundTask& task_;
  HeuristicCost cost_type_;
  ModuleOracle* modules_;

  int num_props_ = 0;
  std::vector<std::int32_t> complement_of_;  ///< atom -> complement prop or -1
  std::vector<AtomId> complemented_atoms_;
  std::vector<Unary> unary_;
  std::vector<std::int32_t> pre_;            ///< flat precondition props
  std::vector<std::int32_t> eff_;            ///< flat effect props
  std::vector<std::int32_t> trigger_begin_;  ///< CSR: prop -> unary ops having it as pre
  std::vector<std::int32_t> triggers_;
  std::vector<std::int32_t> no_pre_unary_;
  std::vector<std::int32_t> goals_;
  std::vector<char> is_goal_;
  std::vector<double> static_cost_;  ///< per operator, after the cost transform; NaN = dynamic
  std::vector<char> relaxed_check_;  ///< per operator: has module conditions to ask relaxed
  std::vector<OperatorId> dynamic_ops_;
  std::vector<std::int32_t> dynamic_unary_;  ///< unary operators of dynamic_ops_
  /// Per unary operator during an evaluation: h_add cost so far and preconditions not yet
  /// reached. One array of pairs, as the trigger loop touches both for the same operator.
  struct UnaryScratch {
    double cost;
    std::int32_t unsatisfied;
  };
  std::vector<UnaryScratch> initial_unary_;  ///< static cost (NaN = dynamic), #preconditions
  /// The same in 8 bytes for tasks whose h_add values are small integers (unit costs, cost + 1
  /// on integral costs): the trigger loop is bound by loads from this array (one per trigger,
  /// scattered: transport p27 has 17 520 triggers over 9 120 operators), and half the bytes
  /// keep it in cache. Exact, like the double version, as long as every value stays below
  /// kMaxBuckets; an evaluation that goes beyond redoes itself with doubles and turns it off.
  struct CompactScratch {
    std::int32_t cost;
    std::int32_t unsatisfied;
  };
  std::vector<CompactScratch> initial_compact_;
  std::vector<CompactScratch> compact_state_;
  bool compact_ = false;
  std::vector<std::int32_t> eff_begin_;  ///< per unary operator + 1 sentinel: its effects in eff_
  bool any_relaxed_check_ = false;
  bool integral_costs_ = true;

  // Scratch for one evaluation.
  std::vector<double> op_cost_;
  std::vector<double> prop_cost_;
  std::vector<std::int32_t> reached_by_;
  std::vector<UnaryScratch> unary_state_;
  std::vector<std::uint32_t> marked_;
  std::vector<std::uint32_t> in_plan_;
  std::vector<std::uint32_t> relaxed_ok_;  ///< (epoch << 1) | ok, per operator
  bool use_buckets_ = true;
  std::uint32_t epoch_ = 0;
  std::vector<std::vector<std::int32_t>> buckets_;  ///< integral costs: Dial's bucket queue
  std::size_t bucket_pos_ = 0;
  std::size_t bucket_end_ = 0;  ///< one past the highest bucket used in this evaluation
  std::size_t queued_ = 0;
  std::vector<std::pair<double, std::int32_t>> heap_;  ///< non-integral costs: binary heap
  std::vector<std::int32_t> stack_;
  double last_hadd_ = 0.0;
  std::vector<RelaxedPlanStep> relaxed_plan_;
};

}  // namespace attache::symbolic
