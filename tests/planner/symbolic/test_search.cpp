// Search engines on small domains: plans are valid when replayed, runs are deterministic, limits,
// cancellation and progress behave, unsolvable tasks are proven unsolvable, and the facade prints
// IPC plans with sequential times for durative actions.
#include <gtest/gtest.h>

#include <string>

#include "planner/symbolic/eager_search.h"
#include "planner/symbolic/ff_heuristic.h"
#include "planner/symbolic/lazy_search.h"
#include "planner/symbolic/novelty_table.h"
#include "planner/symbolic/planner.h"
#include "planner/symbolic/successor_generator.h"
#include "tests/planner/symbolic/search_test_util.h"

namespace attache::symbolic {
namespace {

using test::gripper_domain;
using test::gripper_problem;
using test::ground_text;
using test::replay_reaches_goal;

struct Config {
  const char* name;
  SearchAlgorithm algorithm;
  double weight;
};

std::vector<OperatorId> solve(const GroundTask& t, const Config& c, const SearchLimits& limits,
                              SearchStatus* status, SearchStatistics* stats = nullptr) {
  const SuccessorGenerator gen(t);
  FFHeuristic ff(t, HeuristicCost::PlusOne, nullptr);
  std::unique_ptr<SearchEngine> e;
  if (c.algorithm == SearchAlgorithm::LazyGreedy) {
    LazySearchOptions o;
    o.heuristics = {&ff};
    e = std::make_unique<LazySearch>(t, gen, nullptr, limits, o);
  } else {
    EagerSearchOptions o;
    o.heuristics = {&ff};
    if (c.algorithm == SearchAlgorithm::WeightedAStar) o.weight = c.weight;
    e = std::make_unique<EagerSearch>(t, gen, nullptr, limits, o);
  }
  *status = e->run();
  if (stats) *stats = e->statistics();
  return e->plan();
}

class EveryEngine : public ::testing::TestWithParam<Config> {};

TEST_P(EveryEngine, SolvesGripperWithValidDeterministicPlan) {
  const auto g = ground_text(gripper_domain(), gripper_problem(4));
  SearchStatus s1, s2;
  const auto p1 = solve(g.task, GetParam(), {}, &s1);
  const auto p2 = solve(g.task, GetParam(), {}, &s2);
  ASSERT_EQ(s1, SearchStatus::Solved);
  EXPECT_TRUE(replay_reaches_goal(g.task, p1));
  EXPECT_EQ(p1, p2);
  EXPECT_GE(p1.size(), 11u);  // optimal: 4 picks, 4 drops, 3 moves
}

TEST_P(EveryEngine, ProvesUnsolvable) {
  // The only gripper is never free, so nothing can be picked up.
  const auto g = ground_text(gripper_domain(), R"(
(define (problem g) (:domain gripper)
  (:objects rooma roomb - room b1 b2 - ball left - gripper)
  (:init (at-robby rooma) (at b1 rooma) (at b2 rooma))
  (:goal (and (at b1 roomb))))
)");
  SearchStatus s;
  SearchStatistics st;
  solve(g.task, GetParam(), {}, &s, &st);
  EXPECT_EQ(s, SearchStatus::Unsolvable);
}

INSTANTIATE_TEST_SUITE_P(Search, EveryEngine,
                         ::testing::Values(Config{"lazy", SearchAlgorithm::LazyGreedy, 0},
                                           Config{"gbfs", SearchAlgorithm::EagerGreedy, 0},
                                           Config{"wastar1", SearchAlgorithm::WeightedAStar, 1},
                                           Config{"wastar5", SearchAlgorithm::WeightedAStar, 5}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Search, WeightedAStarWithWeightOneIsOptimalOnGripper) {
  const auto g = ground_text(gripper_domain(), gripper_problem(2));
  SearchStatus s;
  const auto plan = solve(g.task, {"astar", SearchAlgorithm::WeightedAStar, 1.0}, {}, &s);
  ASSERT_EQ(s, SearchStatus::Solved);
  EXPECT_EQ(plan.size(), 5u);  // pick, pick, move, drop, drop
}

TEST(Search, NodeLimitCancellationAndProgress) {
  const auto g = ground_text(gripper_domain(), gripper_problem(12));
  SearchLimits limits;
  limits.node_limit = 5;
  SearchStatus s;
  SearchStatistics st;
  solve(g.task, {"lazy", SearchAlgorithm::LazyGreedy, 0}, limits, &s, &st);
  EXPECT_EQ(s, SearchStatus::NodeLimit);
  EXPECT_EQ(st.expanded, 5);

  CancellationToken token;
  token.cancel();
  SearchLimits cancelled;
  cancelled.cancel = &token;
  solve(g.task, {"gbfs", SearchAlgorithm::EagerGreedy, 0}, cancelled, &s);
  EXPECT_EQ(s, SearchStatus::Cancelled);

  int reports = 0;
  double last_best = kInfinity;
  bool monotone = true;
  SearchLimits progress;
  progress.progress = [&](const SearchProgress& p) {
    ++reports;
    monotone = monotone && p.best_h <= last_best;
    last_best = p.best_h;
  };
  solve(g.task, {"lazy", SearchAlgorithm::LazyGreedy, 0}, progress, &s);
  EXPECT_EQ(s, SearchStatus::Solved);
  EXPECT_GT(reports, 1);  // every improvement of the best h is reported
  EXPECT_TRUE(monotone);
}

TEST(Search, TimeLimitStopsALargeUnsolvableSearch) {
  // One ball in both grippers at once: relaxed-reachable (FF never sees the dead end) but
  // impossible, so the search would have to exhaust ~4^12 states.
  std::string p = gripper_problem(12);
  const std::size_t goal = p.find("(:goal");
  p = p.substr(0, goal) + "(:goal (and (carry b1 left) (carry b1 right))))";
  const auto g = ground_text(gripper_domain(), p);
  SearchLimits limits;
  limits.time_limit_seconds = 0.2;
  SearchStatus s;
  SearchStatistics st;
  solve(g.task, {"gbfs", SearchAlgorithm::EagerGreedy, 0}, limits, &s, &st);
  EXPECT_EQ(s, SearchStatus::TimedOut);
  EXPECT_LT(st.search_seconds, 1.0);
}

TEST(Planner, DurativePlanHasSequentialTimesAndIpcFormat) {
  const auto g = ground_text(R"(
(define (domain dur)
  (:requirements :durative-actions :typing :fluents)
  (:types loc)
  (:predicates (at ?l - loc) (road ?a ?b - loc))
  (:functions (dist ?a ?b - loc))
  (:durative-action drive
    :parameters (?a ?b - loc)
    :duration (= ?duration (dist ?a ?b))
    :condition (and (at start (at ?a)) (at start (road ?a ?b)))
    :effect (and (at start (not (at ?a))) (at end (at ?b)))))
)",
                             R"(
(define (problem p) (:domain dur)
  (:objects x y z - loc)
  (:init (at x) (road x y) (road y z) (= (dist x y) 2.5) (= (dist y z) 4))
  (:goal (at z))
  (:metric minimize (total-time)))
)");
  PlannerOptions o;
  const PlanResult r = plan(g.domain, g.problem, o);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(format_ipc_plan(r), "0.000: (drive x y) [2.500]\n2.500: (drive y z) [4.000]\n");
  EXPECT_DOUBLE_EQ(r.makespan, 6.5);
  EXPECT_DOUBLE_EQ(r.cost, 6.5);
  EXPECT_GT(r.peak_memory_bytes, 0u);
}

TEST(Planner, ParsesSearchFlags) {
  PlannerOptions o;
  parse_search_algorithm("wastar:3", o);
  EXPECT_EQ(o.algorithm, SearchAlgorithm::WeightedAStar);
  EXPECT_DOUBLE_EQ(o.weight, 3.0);
  parse_search_algorithm("gbfs", o);
  EXPECT_EQ(o.algorithm, SearchAlgorithm::EagerGreedy);
  EXPECT_THROW(parse_search_algorithm("wastar:0", o), UsageError);
  EXPECT_THROW(parse_search_algorithm("wastar:x", o), UsageError);
  EXPECT_THROW(parse_search_algorithm("astar", o), UsageError);
  EXPECT_THROW(parse_search_algorithm("lazy-gbfs(ff,landmarks)", o), UsageError);
}

TEST(Planner, PortfolioIsTheDefaultAndExplicitSearchesDoNotRestart) {
  PlannerOptions o;
  EXPECT_EQ(o.algorithm, SearchAlgorithm::LazyGreedy);
  EXPECT_TRUE(o.goal_count);
  EXPECT_EQ(o.restart_after_expansions, kDefaultRestartAfterExpansions);
  parse_search_algorithm("lazy-gbfs", o);
  EXPECT_FALSE(o.goal_count);
  EXPECT_EQ(o.restart_after_expansions, 0);
  parse_search_algorithm("gbfs(ff,goalcount)", o);
  EXPECT_EQ(o.algorithm, SearchAlgorithm::EagerGreedy);
  EXPECT_TRUE(o.goal_count);
  parse_search_algorithm("lazy-gbfs(ff)", o);
  EXPECT_FALSE(o.goal_count);
  parse_search_algorithm("portfolio", o);
  EXPECT_EQ(o.algorithm, SearchAlgorithm::LazyGreedy);
  EXPECT_TRUE(o.goal_count);
  EXPECT_EQ(o.restart_after_expansions, kDefaultRestartAfterExpansions);
}

TEST(NoveltyTable, NovelIffAnAtomIsNewWithinTheSameHeuristicValue) {
  const auto g = ground_text(gripper_domain(), gripper_problem(2));
  StateLayout layout(g.task);
  const StateBuffer init = make_initial_state(g.task, &layout);
  StateBuffer other = init;
  AtomId absent = -1;  // an atom false initially
  for (AtomId a = 0; a < g.task.num_atoms() && absent < 0; ++a) {
    if (!init.atom(a)) absent = a;
  }
  ASSERT_GE(absent, 0);
  other.set_atom(absent);
  NoveltyTable t;
  EXPECT_TRUE(t.unseen(5.0, absent));
  EXPECT_EQ(t.novelty(init.view(), 5.0), NoveltyTable::kNovel);
  EXPECT_EQ(t.novelty(init.view(), 5.0), NoveltyTable::kNotNovel);  // nothing new
  EXPECT_EQ(t.novelty(init.view(), 4.0), NoveltyTable::kNovel);     // other partition
  EXPECT_TRUE(t.unseen(5.0, absent));
  EXPECT_EQ(t.novelty(other.view(), 5.0), NoveltyTable::kNovel);  // one new atom
  EXPECT_FALSE(t.unseen(5.0, absent));
  EXPECT_EQ(t.novelty(other.view(), 5.0), NoveltyTable::kNotNovel);
  EXPECT_TRUE(t.unseen(4.0, absent));
}

TEST(Planner, NoveltyListTakesPartInEagerSearch) {
  PlannerOptions o;
  parse_search_algorithm("gbfs(ff,goalcount,novelty)", o);
  EXPECT_EQ(o.algorithm, SearchAlgorithm::EagerGreedy);
  EXPECT_TRUE(o.goal_count);
  EXPECT_TRUE(o.novelty_list);
  EXPECT_THROW(parse_search_algorithm("lazy-gbfs(ff,novelty)", o), UsageError);
  EXPECT_THROW(parse_search_algorithm("gbfs(novelty)", o), UsageError);
  parse_search_algorithm("portfolio(novelty)", o);
  EXPECT_TRUE(o.novelty_list);
  EXPECT_TRUE(o.pair_dead_end_check);
  parse_search_algorithm("portfolio", o);
  EXPECT_FALSE(o.novelty_list);
  EXPECT_TRUE(o.plateau_restart);  // the restart after a plateau, not a dead-end-heavy search
  parse_search_algorithm("gbfs(ff)", o);
  EXPECT_FALSE(o.plateau_restart);
  EXPECT_FALSE(PlannerOptions{}.plateau_restart);  // the integrated planner keeps one search

  const auto g = ground_text(gripper_domain(), gripper_problem(8));
  PlannerOptions with;
  parse_search_algorithm("gbfs(ff,novelty)", with);
  PlannerOptions without;
  parse_search_algorithm("gbfs(ff)", without);
  const PlanResult a = plan_ground(g.domain, g.problem, g.task, with);
  const PlanResult b = plan_ground(g.domain, g.problem, g.task, without);
  ASSERT_EQ(a.status, SearchStatus::Solved);
  ASSERT_EQ(b.status, SearchStatus::Solved);
  EXPECT_EQ(a.algorithm, "gbfs+novelty");
  EXPECT_EQ(b.algorithm, "gbfs");
  // Every third pick comes from the novelty list, so the expansion order differs.
  EXPECT_NE(a.search.expanded, b.search.expanded);
  EXPECT_TRUE(replay_reaches_goal(g.task, [&] {
    std::vector<OperatorId> ops;
    for (const PlannedStep& s : a.steps) ops.push_back(s.op);
    return ops;
  }()));
  // Deterministic.
  EXPECT_EQ(plan_ground(g.domain, g.problem, g.task, with).search.expanded, a.search.expanded);
}

TEST(Planner, PortfolioRestartsWithoutPreferredOperatorsAndStillSolves) {
  const auto g = ground_text(gripper_domain(), gripper_problem(4));
  PlannerOptions o;
  o.restart_after_expansions = 3;  // far fewer than the plan needs
  const PlanResult r = plan_ground(g.domain, g.problem, g.task, o);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.search.restarts, 1);
  EXPECT_EQ(r.algorithm, "lazy-gbfs(ff,goalcount) then lazy-gbfs(ff,goalcount,no-preferred)");
  EXPECT_GT(r.search.expanded, 3);
  EXPECT_TRUE(replay_reaches_goal(g.task, [&] {
    std::vector<OperatorId> ops;
    for (const PlannedStep& s : r.steps) ops.push_back(s.op);
    return ops;
  }()));

  // A node limit is shared by both searches: the second gets what the first left.
  o.limits.node_limit = 5;
  const PlanResult limited = plan_ground(g.domain, g.problem, g.task, o);
  EXPECT_EQ(limited.status, SearchStatus::NodeLimit);
  EXPECT_EQ(limited.search.expanded, 5);
}

}  // namespace
}  // namespace attache::symbolic
