// The eager search's relaxed-plan lookahead (EagerSearchOptions::lookahead; the portfolio's
// plateau restart that uses it is tested in test_plateau_restart.cpp). Plans are checked by the
// independent validator after a round trip through the IPC format, module conditions included: a
// lookahead that skipped a module check or lost an operator of its path gives a plan the validator
// refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "planner/symbolic/eager_search.h"
#include "planner/symbolic/ff_heuristic.h"
#include "planner/symbolic/module_cache.h"
#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/plan_reader.h"
#include "planner/symbolic/plan_validator.h"
#include "planner/symbolic/planner.h"
#include "planner/symbolic/successor_generator.h"
#include "tests/planner/symbolic/search_test_util.h"

namespace attache::symbolic {
namespace {

using test::ground_text;
using test::Grounded;
using test::validate_ops;

constexpr int kBalls = 8;

/// The plateau restart's configuration (deferred evaluation of every successor, unit-cost FF),
/// with or without the lookahead.
test::EagerRun run_deferred(const GroundTask& t, bool lookahead, ModuleOracle* modules = nullptr,
                            const SearchLimits& limits = {}) {
  EagerSearchOptions o;
  o.defer_non_preferred = true;
  o.defer_preferred = true;
  o.lookahead = lookahead;
  return test::run_eager_ff(t, o, HeuristicCost::One, modules, limits);
}

TEST(Lookahead, ReachesTheGoalWithFewerExpansionsAndAValidPlan) {
  const Grounded g = ground_text(test::gripper_domain(), test::gripper_problem(kBalls, 3));
  const test::EagerRun plain = run_deferred(g.task, false);
  const test::EagerRun ahead = run_deferred(g.task, true);
  ASSERT_EQ(plain.status, SearchStatus::Solved);
  ASSERT_EQ(ahead.status, SearchStatus::Solved);
  EXPECT_EQ(plain.stats.lookahead_states, 0);
  EXPECT_GT(ahead.stats.lookahead_states, 0);
  // Every lookahead state is reached by at least two operators.
  EXPECT_GE(ahead.stats.lookahead_steps, 2 * ahead.stats.lookahead_states);
  EXPECT_LT(ahead.stats.expanded, plain.stats.expanded);
  RecordProperty("expanded_plain", std::to_string(plain.stats.expanded));
  RecordProperty("expanded_lookahead", std::to_string(ahead.stats.expanded));
  // The plan holds every operator of every lookahead on its path: it replays to the goal.
  EXPECT_TRUE(test::replay_reaches_goal(g.task, ahead.plan));
  const ValidationResult v = validate_ops(g, ahead.plan);
  EXPECT_TRUE(v.valid) << v.reason;
  // Deterministic.
  const test::EagerRun again = run_deferred(g.task, true);
  EXPECT_EQ(again.plan, ahead.plan);
  EXPECT_EQ(again.stats.lookahead_states, ahead.stats.lookahead_states);
}

// The lookahead polls the search's limits between its steps like the main loop between
// expansions: a run cancelled before it starts stops with Cancelled before the root's lookahead
// applies a single operator (without the poll it carried out the root's relaxed plan first).
TEST(Lookahead, StopsAtACancellationBeforeApplyingAnOperator) {
  const Grounded g = ground_text(test::gripper_domain(), test::gripper_problem(kBalls, 3));
  CancellationToken cancel;
  cancel.cancel();
  SearchLimits limits;
  limits.cancel = &cancel;
  const test::EagerRun r = run_deferred(g.task, true, nullptr, limits);
  EXPECT_EQ(r.status, SearchStatus::Cancelled);
  EXPECT_EQ(r.stats.lookahead_steps, 0);
  EXPECT_EQ(r.stats.lookahead_states, 0);
  EXPECT_EQ(r.stats.expanded, 0);
  EXPECT_TRUE(r.plan.empty());
}

// Transport with the cube-packing check of TFD/M's transport-modules (libtransportModule.so):
// a truck of capacity 75 holds one package of size 20 (the README's packing), so FF's relaxed
// plan — which loads both packages at once — is only partly applicable.
const char* kTransport = R"(
(define (domain transport)
  (:requirements :typing :durative-actions :numeric-fluents :modules)
  (:types location locatable - object vehicle package - locatable)
  (:modules (can_load ?v - vehicle ?p - package conditionchecker can_load@libtransportModule.so))
  (:predicates (road ?l1 ?l2 - location) (at ?x - locatable ?y - location)
               (in ?x - package ?y - vehicle) (ready-loading ?v - vehicle))
  (:functions (capacity ?v - vehicle) (road-length ?l1 ?l2 - location)
              (package-size ?p - package))
  (:durative-action drive :parameters (?v - vehicle ?l1 ?l2 - location)
    :duration (= ?duration (road-length ?l1 ?l2))
    :condition (and (at start (at ?v ?l1)) (at start (road ?l1 ?l2)))
    :effect (and (at start (not (at ?v ?l1))) (at end (at ?v ?l2))))
  (:durative-action pick-up :parameters (?v - vehicle ?l - location ?p - package)
    :duration (= ?duration 1)
    :condition (and (at start (at ?v ?l)) (over all (at ?v ?l)) (at start (at ?p ?l))
                    (at start (>= (capacity ?v) (package-size ?p)))
                    (at start (ready-loading ?v)) (at start ([can_load ?v ?p])))
    :effect (and (at start (not (at ?p ?l))) (at end (in ?p ?v))
                 (at start (decrease (capacity ?v) (package-size ?p)))
                 (at start (not (ready-loading ?v))) (at end (ready-loading ?v))))
  (:durative-action drop :parameters (?v - vehicle ?l - location ?p - package)
    :duration (= ?duration 1)
    :condition (and (at start (at ?v ?l)) (over all (at ?v ?l)) (at start (in ?p ?v))
                    (at start (ready-loading ?v)))
    :effect (and (at start (not (in ?p ?v))) (at end (at ?p ?l))
                 (at end (increase (capacity ?v) (package-size ?p)))
                 (at start (not (ready-loading ?v))) (at end (ready-loading ?v)))))
)";

const char* kTransportProblem = R"(
(define (problem two-packages) (:domain transport)
  (:objects a b c - location t - vehicle p1 p2 - package)
  (:init (road a b) (road b a) (road b c) (road c b) (= (road-length a b) 1)
         (= (road-length b a) 1) (= (road-length b c) 1) (= (road-length c b) 1)
         (at t a) (ready-loading t) (= (capacity t) 75)
         (at p1 a) (= (package-size p1) 20) (at p2 a) (= (package-size p2) 20))
  (:goal (and (at p1 c) (at p2 c))))
)";

TEST(Lookahead, ChecksModuleConditionsAndDropsTheRefusedOperators) {
  const Grounded g = ground_text(kTransport, kTransportProblem);
  const ModuleSearchPath path{{ATTACHE_TEST_MODULE_DIR}, false};
  ModuleRuntime runtime(g.domain, g.problem, path);
  runtime.init();
  MemoizingModuleOracle oracle(g.task, runtime, true);
  const test::EagerRun ahead = run_deferred(g.task, true, &oracle);
  ASSERT_EQ(ahead.status, SearchStatus::Solved);
  EXPECT_GT(ahead.stats.lookahead_states, 0);
  // can_load refuses the second load (the relaxed plan's second pick-up, and the expansions'
  // successors while the truck is full).
  EXPECT_GT(ahead.stats.rejected_by_conditions, 0);
  // Two trips: the validator's own module runtime re-checks every can_load of the plan.
  ModuleRuntime check(g.domain, g.problem, path);
  check.init();
  const ValidationResult v = validate_ops(g, ahead.plan, &check);
  EXPECT_TRUE(v.valid) << v.reason;
  int pick_ups = 0;
  for (OperatorId o : ahead.plan) pick_ups += g.task.operators[o].name.rfind("(pick-up", 0) == 0;
  EXPECT_EQ(pick_ups, 2);
}

/// kTransport on a `side` x `side` grid of two-way roads, `trucks` trucks (capacity 75: one
/// package of size 20 each, by can_load's packing) and `packages` packages from one random place
/// to another; road lengths 10-49 and all places from a fixed linear congruential sequence. Several
/// trucks share FF's relaxed drives, so, as on TFD/M's transport p24-p30, FF rises at many steps of
/// a plan (docs/pddl.md) — but the task is small enough for the restart without the lookahead to
/// finish.
std::string transport_grid_problem(int side, int trucks, int packages, std::uint32_t seed) {
  // glibc's rand() constants, taken modulo 2^31, bits 8 and up: the same task on every platform.
  constexpr std::uint64_t kMultiplier = 1103515245;
  constexpr std::uint64_t kIncrement = 12345;
  constexpr std::uint64_t kModulus = std::uint64_t{1} << 31;
  constexpr int kLowBitsDropped = 8;
  constexpr int kMinRoadLength = 10;
  constexpr int kRoadLengthRange = 40;
  std::uint64_t x = seed;
  const auto next = [&](int n) {
    x = (x * kMultiplier + kIncrement) % kModulus;
    return static_cast<int>((x >> kLowBitsDropped) % static_cast<std::uint64_t>(n));
  };
  std::vector<std::string> places;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      places.push_back("l" + std::to_string(i) + "-" + std::to_string(j));
  std::string objects, init, goal;
  for (const std::string& p : places) objects += " " + p;
  objects += " - location";
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      for (const auto& [di, dj] : {std::pair{0, 1}, std::pair{1, 0}}) {
        if (i + di >= side || j + dj >= side) continue;
        const std::string& a = places[i * side + j];
        const std::string& b = places[(i + di) * side + j + dj];
        const std::string length = std::to_string(kMinRoadLength + next(kRoadLengthRange));
        init += " (road " + a + " " + b + ") (road " + b + " " + a + ") (= (road-length " + a +
                " " + b + ") " + length + ") (= (road-length " + b + " " + a + ") " + length + ")";
      }
    }
  }
  const int n = static_cast<int>(places.size());
  for (int t = 0; t < trucks; ++t) {
    const std::string truck = "t" + std::to_string(t);
    objects += " " + truck;
    init += " (at " + truck + " " + places[next(n)] + ") (ready-loading " + truck +
            ") (= (capacity " + truck + ") 75)";
  }
  objects += " - vehicle";
  for (int p = 0; p < packages; ++p) {
    const std::string package = "p" + std::to_string(p);
    const int from = next(n);
    int to = next(n);
    while (to == from) to = next(n);
    objects += " " + package;
    init += " (at " + package + " " + places[from] + ") (= (package-size " + package + ") 20)";
    goal += " (at " + package + " " + places[to] + ")";
  }
  return "(define (problem transport-grid) (:domain transport) (:objects" + objects +
         " - package) (:init" + init + ") (:goal (and" + goal +
         ")) (:metric minimize (total-time)))";
}

// The repository's own instance of what the lookahead is for (TFD/M's transport p29, which needs
// ../shared, is in test_tfd_modular.cpp): the portfolio's plateau restart with the lookahead
// crosses FF's plateaus in a handful of expansions; the same restart without it searches them.
// Expansions are deterministic; the first search is cut short so that both runs restart at once.
TEST(Lookahead, PlateauRestartCrossesTransportsPlateausInFarFewerExpansions) {
  constexpr int kSide = 5;
  constexpr int kTrucks = 3;
  constexpr int kPackages = 10;
  constexpr std::uint32_t kSeed = 1;
  constexpr std::int64_t kShortFirstSearch = 50;
  /// Far above what the restart without the lookahead needs here (7 496 expansions).
  constexpr std::int64_t kExpansionBound = 100000;
  /// "Far fewer": measured 2 against 7 496.
  constexpr std::int64_t kAtLeastTimesFewer = 10;
  const Grounded g =
      ground_text(kTransport, transport_grid_problem(kSide, kTrucks, kPackages, kSeed));
  PlannerOptions o;
  parse_search_algorithm("portfolio", o);
  o.restart_after_expansions = kShortFirstSearch;
  o.limits.node_limit = kExpansionBound;
  o.module_path = ModuleSearchPath{{ATTACHE_TEST_MODULE_DIR}, false};
  const ModuleSearchPath& path = o.module_path;
  const PlanResult ahead = plan_ground(g.domain, g.problem, g.task, o);
  o.plateau_lookahead = false;
  const PlanResult plain = plan_ground(g.domain, g.problem, g.task, o);
  for (const PlanResult* r : {&ahead, &plain}) {
    SCOPED_TRACE(r->algorithm);
    ASSERT_EQ(r->status, SearchStatus::Solved) << to_string(r->status);
    EXPECT_EQ(r->search.restarts, 1);
    EXPECT_EQ(r->search.expanded - r->solving_expanded, kShortFirstSearch);
    ModuleRuntime check(g.domain, g.problem, path);
    check.init();
    const ValidationResult v = test::validate_steps(g, *r, &check);
    EXPECT_TRUE(v.valid) << v.reason << "\n" << format_ipc_plan(*r);
  }
  EXPECT_NE(ahead.algorithm.find("then gbfs(ff-unit,goalcount)+novelty+deferred(all)+lookahead"),
            std::string::npos)
      << ahead.algorithm;
  EXPECT_GT(ahead.search.lookahead_states, 0);
  EXPECT_EQ(plain.algorithm.find("+lookahead"), std::string::npos) << plain.algorithm;
  EXPECT_EQ(plain.search.lookahead_states, 0);
  RecordProperty("restart_expanded_lookahead", std::to_string(ahead.solving_expanded));
  RecordProperty("restart_expanded_plain", std::to_string(plain.solving_expanded));
  EXPECT_GE(plain.solving_expanded,
            kAtLeastTimesFewer * std::max<std::int64_t>(ahead.solving_expanded, 1))
      << "the lookahead's restart took " << ahead.solving_expanded << " expansions, the plain "
      << "restart " << plain.solving_expanded << ": the task no longer shows the plateau";
}

}  // namespace
}  // namespace attache::symbolic
