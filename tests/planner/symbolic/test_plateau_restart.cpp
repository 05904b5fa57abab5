// The portfolio's plateau restart and the eager search's deferred evaluation on an in-repo task
// (the benchmark-driven checks in test_tfd_modular.cpp skip without ../shared): gripper with
// action costs, so the portfolio first searches with unit costs and restarts eager. Plans are
// checked by the independent validator after a round trip through the IPC format.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <utility>

#include "planner/symbolic/eager_search.h"
#include "planner/symbolic/ff_heuristic.h"
#include "planner/symbolic/lazy_search.h"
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
using test::validate_steps;

// Moving costs more than handling a ball: the costs differ, so the portfolio's first search uses
// unit costs (distance_first) and its restart is eager.
const char* kCostGripper = R"(
(define (domain cost-gripper)
  (:requirements :strips :typing :action-costs)
  (:types room ball gripper)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free ?g - gripper)
               (carry ?b - ball ?g - gripper))
  (:functions (total-cost))
  (:action move :parameters (?from ?to - room)
    :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from)) (increase (total-cost) 3)))
  (:action pick :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (at ?b ?r) (at-robby ?r) (free ?g))
    :effect (and (carry ?b ?g) (not (at ?b ?r)) (not (free ?g)) (increase (total-cost) 1)))
  (:action drop :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (carry ?b ?g) (at-robby ?r))
    :effect (and (at ?b ?r) (free ?g) (not (carry ?b ?g)) (increase (total-cost) 1))))
)";

/// `balls` balls from rooma to roomc; three rooms so that most moves are not preferred.
std::string cost_gripper_problem(int balls) {
  std::string objs, init, goal;
  for (int i = 1; i <= balls; ++i) {
    const std::string b = "b" + std::to_string(i);
    objs += " " + b;
    init += " (at " + b + " rooma)";
    goal += " (at " + b + " roomc)";
  }
  return "(define (problem g) (:domain cost-gripper) (:objects rooma roomb roomc - room" + objs +
         " - ball left right - gripper) (:init (= (total-cost) 0) (at-robby rooma) (free left)"
         " (free right)" +
         init + ") (:goal (and" + goal + ")) (:metric minimize (total-cost)))";
}

constexpr int kBalls = 6;
/// Far fewer expansions than any plan needs (6 balls: at least 6 picks, 6 drops, 5 moves), so
/// the first search always runs out of its budget — a forced stall.
constexpr std::int64_t kTinyRestartBudget = 3;

PlannerOptions stalling_portfolio() {
  PlannerOptions o;
  parse_search_algorithm("portfolio", o);  // what `attache-cli plan` runs
  o.restart_after_expansions = kTinyRestartBudget;
  return o;
}

TEST(PlateauRestart, PortfolioRestartAlternatesNoveltyAndDefersNonPreferredSuccessors) {
  const Grounded g = ground_text(kCostGripper, cost_gripper_problem(kBalls));
  PlannerOptions o = stalling_portfolio();
  // The lookahead reaches this goal from the restart's initial state without deferring a
  // successor (LooksAheadAlongRelaxedPlansUnlessTurnedOff below); off, the deferral is seen.
  o.plateau_lookahead = false;
  const PlanResult r = plan_ground(g.domain, g.problem, g.task, o);
  ASSERT_EQ(r.status, SearchStatus::Solved) << to_string(r.status);
  // The first (lazy, unit-cost) search stalled without retiring the goal count for dead ends:
  // a plateau stall, so the restart is eager with the novelty list and deferred evaluation.
  EXPECT_EQ(r.search.restarts, 1);
  EXPECT_EQ(r.search.retired_heuristics, 0);
  EXPECT_NE(r.algorithm.find("lazy-gbfs(ff-unit,goalcount) then "
                             "gbfs(ff-unit,goalcount)+novelty+deferred"),
            std::string::npos)
      << r.algorithm;
  EXPECT_GT(r.search.deferred, 0);  // successors really were queued unevaluated
  RecordProperty("deferred", std::to_string(r.search.deferred));
  const ValidationResult v = validate_steps(g, r);
  EXPECT_TRUE(v.valid) << v.reason << "\n" << format_ipc_plan(r);
  EXPECT_EQ(v.steps_applied, r.steps.size());

  // Deterministic.
  const PlanResult again = plan_ground(g.domain, g.problem, g.task, o);
  EXPECT_EQ(again.search.evaluated, r.search.evaluated);
  EXPECT_EQ(again.search.deferred, r.search.deferred);

  // Without plateau_restart the same stalled search restarts plain eager: every successor is
  // evaluated before it is queued and there is no novelty list.
  PlannerOptions plain_options = o;
  plain_options.plateau_restart = false;
  const PlanResult plain = plan_ground(g.domain, g.problem, g.task, plain_options);
  ASSERT_EQ(plain.status, SearchStatus::Solved) << to_string(plain.status);
  EXPECT_EQ(plain.search.restarts, 1);
  EXPECT_EQ(plain.algorithm.find("+novelty"), std::string::npos) << plain.algorithm;
  EXPECT_EQ(plain.algorithm.find("+deferred"), std::string::npos) << plain.algorithm;
  EXPECT_EQ(plain.search.deferred, 0);
  EXPECT_TRUE(validate_steps(g, plain).valid);
}

TEST(PlateauRestart, LooksAheadAlongRelaxedPlansUnlessTurnedOff) {
  const Grounded g = ground_text(kCostGripper, cost_gripper_problem(kBalls));
  PlannerOptions o = stalling_portfolio();
  const PlanResult r = plan_ground(g.domain, g.problem, g.task, o);
  ASSERT_EQ(r.status, SearchStatus::Solved) << to_string(r.status);
  EXPECT_NE(r.algorithm.find("+deferred(all)+lookahead"), std::string::npos) << r.algorithm;
  EXPECT_GT(r.search.lookahead_states, 0);
  const ValidationResult v = validate_steps(g, r);
  EXPECT_TRUE(v.valid) << v.reason << "\n" << format_ipc_plan(r);
  o.plateau_lookahead = false;
  const PlanResult off = plan_ground(g.domain, g.problem, g.task, o);
  ASSERT_EQ(off.status, SearchStatus::Solved) << to_string(off.status);
  EXPECT_EQ(off.algorithm.find("+lookahead"), std::string::npos) << off.algorithm;
  EXPECT_EQ(off.search.lookahead_states, 0);
  EXPECT_TRUE(validate_steps(g, off).valid);
}

TEST(PlateauRestart, ImprovementBudgetCountsTheRestartNotTheStalledSearch) {
  const Grounded g = ground_text(kCostGripper, cost_gripper_problem(kBalls));
  PlannerOptions o = stalling_portfolio();
  // Without an improvement search the total is the stalled search plus the restart.
  o.improve_min_expansions = 0;
  o.improve_fraction = 0.0;
  const PlanResult first = plan_ground(g.domain, g.problem, g.task, o);
  ASSERT_EQ(first.status, SearchStatus::Solved) << to_string(first.status);
  ASSERT_EQ(first.search.restarts, 1);
  EXPECT_EQ(first.improvement_node_limit, 0);
  const std::int64_t restart_expanded = first.search.expanded - kTinyRestartBudget;
  EXPECT_EQ(first.solving_expanded, restart_expanded);
  // A large fraction makes the difference to a budget that also counts the stalled search's
  // expansions (fraction × kTinyRestartBudget more) plain.
  constexpr double kFraction = 10.0;
  o.improve_fraction = kFraction;
  // By default a plan from the restart is not improved at all.
  const PlanResult kept = plan_ground(g.domain, g.problem, g.task, o);
  ASSERT_EQ(kept.status, SearchStatus::Solved);
  EXPECT_EQ(kept.improvement_node_limit, 0);
  EXPECT_EQ(kept.search.expanded, first.search.expanded);
  EXPECT_EQ(kept.algorithm.find("cheaper"), std::string::npos) << kept.algorithm;
  EXPECT_EQ(kept.algorithm.find("improved"), std::string::npos) << kept.algorithm;
  o.improve_after_restart = true;
  const PlanResult r = plan_ground(g.domain, g.problem, g.task, o);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.solving_expanded, restart_expanded);
  EXPECT_EQ(r.improvement_node_limit,
            static_cast<std::int64_t>(kFraction * static_cast<double>(restart_expanded)));
  EXPECT_LE(r.search.expanded - first.search.expanded, r.improvement_node_limit);
  EXPECT_TRUE(validate_steps(g, r).valid);
  // Without a restart the search that found the plan is the first one.
  const Grounded small = ground_text(kCostGripper, cost_gripper_problem(2));
  PlannerOptions plain;
  parse_search_algorithm("portfolio", plain);
  plain.improve_min_expansions = 0;
  plain.improve_fraction = 0.0;
  const PlanResult once = plan_ground(small.domain, small.problem, small.task, plain);
  ASSERT_EQ(once.status, SearchStatus::Solved);
  EXPECT_EQ(once.search.restarts, 0);
  EXPECT_EQ(once.solving_expanded, once.search.expanded);
}

TEST(PlateauRestart, PortfolioThatDoesNotStallDefersNothing) {
  // A first search that does not stall (enough budget) never restarts, so the options alone
  // do not defer anything: deferral belongs to the restart only.
  const Grounded g = ground_text(kCostGripper, cost_gripper_problem(2));
  PlannerOptions o;
  parse_search_algorithm("portfolio", o);
  const PlanResult r = plan_ground(g.domain, g.problem, g.task, o);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.search.restarts, 0);
  EXPECT_EQ(r.search.deferred, 0);
  EXPECT_EQ(r.search.lookahead_states, 0);
  EXPECT_EQ(r.algorithm.find("+lookahead"), std::string::npos) << r.algorithm;
}

// The default configuration as documented (docs/pddl.md, "portfolio (default)"; `attache-cli
// plan` runs it, tests/app/test_plan_command.cpp checks that end): the plateau restart — eager,
// every successor deferred, the novelty list and the relaxed-plan lookahead — runs only once the
// lazy first search has stalled for --restart-stall expansions, and only where the docs say: on a
// task whose actions cost different amounts whose first search kept the goal count. Nothing here
// overrides a budget; tests/data/pddl/plateau-trap/domain.pddl explains the task, on which the
// first search stalls after about 12 000 cheap expansions (~0.1 s).
constexpr std::int64_t kDocumentedRestartStall = 12000;  // --restart-stall's default
constexpr std::int64_t kDocumentedRestartAfter = 20000;  // --restart-after's default
/// The first search's stall plus room for the restart: bounds the runs that do not solve.
constexpr std::int64_t kStallAndRestartBudget = kDocumentedRestartStall + 2000;

Grounded plateau_trap(const std::string& problem_file) {
  const std::string dir = "pddl/plateau-trap/";
  return ground_text(attache::test::read_test_data(dir + "domain.pddl"),
                     attache::test::read_test_data(dir + problem_file), "plateau-trap.pddl");
}

PlannerOptions default_portfolio() {
  PlannerOptions o;
  parse_search_algorithm("portfolio", o);
  return o;
}

/// The configuration's name before and after " then " (the first search, the restart).
std::pair<std::string, std::string> first_and_restart(const std::string& algorithm) {
  const std::size_t then = algorithm.find(" then ");
  if (then == std::string::npos) return {algorithm, ""};
  return {algorithm.substr(0, then), algorithm.substr(then + 6)};
}

TEST(DefaultPortfolio, PlateauRestartWithLookaheadRunsOnceTheFirstSearchHasStalled) {
  const Grounded g = plateau_trap("problem.pddl");
  const PlanResult r = plan_ground(g.domain, g.problem, g.task, default_portfolio());
  ASSERT_EQ(r.status, SearchStatus::Solved) << to_string(r.status) << ": " << r.algorithm;
  const ValidationResult v = validate_steps(g, r);
  EXPECT_TRUE(v.valid) << v.reason << "\n" << format_ipc_plan(r);
  // One restart, and no improvement search after it (a restart's plan is kept as it is), so
  // the expansions split into the first search's and the restart's.
  EXPECT_EQ(r.search.restarts, 1);
  EXPECT_EQ(r.search.retired_heuristics, 0);  // no dead ends FF sees: a plateau stall
  EXPECT_EQ(r.improvement_node_limit, 0);
  const std::int64_t first_search = r.search.expanded - r.solving_expanded;
  RecordProperty("first_search_expanded", std::to_string(first_search));
  RecordProperty("restart_expanded", std::to_string(r.solving_expanded));
  // Deferred until the stall: the first search ran its documented stall limit beyond the
  // expansion of its best FF value, and stopped before the expansion budget.
  EXPECT_GT(first_search, kDocumentedRestartStall);
  EXPECT_LT(first_search, kDocumentedRestartAfter);
  // The first search is the plain lazy one; the lookahead and the deferral are the restart's.
  const auto [first, restart] = first_and_restart(r.algorithm);
  EXPECT_EQ(first, "lazy-gbfs(ff-unit,goalcount)") << r.algorithm;
  EXPECT_EQ(restart, "gbfs(ff-unit,goalcount)+novelty+deferred(all)+lookahead") << r.algorithm;
  EXPECT_GT(r.search.deferred, 0);
  EXPECT_GT(r.search.lookahead_states, 0);
}

TEST(DefaultPortfolio, NoPlateauRestartWhereTheDocumentedConfigurationHasNone) {
  // The same stall with unit costs: the restart is lazy GBFS without the preferred-operator
  // queues (the IPC configuration), nothing deferred, no lookahead.
  PlannerOptions bounded = default_portfolio();
  bounded.limits.node_limit = kStallAndRestartBudget;
  const Grounded unit = plateau_trap("problem-unit-cost.pddl");
  const PlanResult u = plan_ground(unit.domain, unit.problem, unit.task, bounded);
  EXPECT_EQ(u.search.restarts, 1) << u.algorithm;
  EXPECT_EQ(first_and_restart(u.algorithm).second, "lazy-gbfs(ff,goalcount,no-preferred)")
      << u.algorithm;
  EXPECT_EQ(u.search.deferred, 0);
  EXPECT_EQ(u.search.lookahead_states, 0);
  // PlannerOptions' own defaults (the integrated planner's: one kind of search, no portfolio
  // extras) restart lazily on the task with costs too.
  PlannerOptions plain;
  plain.limits.node_limit = kStallAndRestartBudget;
  const Grounded costs = plateau_trap("problem.pddl");
  const PlanResult p = plan_ground(costs.domain, costs.problem, costs.task, plain);
  EXPECT_EQ(p.search.restarts, 1) << p.algorithm;
  EXPECT_EQ(p.algorithm.find("+deferred"), std::string::npos) << p.algorithm;
  EXPECT_EQ(p.algorithm.find("+lookahead"), std::string::npos) << p.algorithm;
  EXPECT_EQ(p.search.deferred, 0);
  EXPECT_EQ(p.search.lookahead_states, 0);
}

TEST(StallLimit, LazySearchStopsAfterThatManyExpansionsWithoutABetterValue) {
  const Grounded g = ground_text(kCostGripper, cost_gripper_problem(kBalls));
  const SuccessorGenerator gen(g.task);
  FFHeuristic ff(g.task, HeuristicCost::One, nullptr);
  LazySearchOptions o;
  o.heuristics = {&ff};
  constexpr std::int64_t kStall = 2;
  SearchLimits limits;
  limits.stall_limit = kStall;
  std::int64_t last_improvement = -1;
  double best = kInfinity;
  // The progress callback runs whenever the best value improves (and on its interval, which
  // never passes here: one-hour interval).
  limits.progress_interval_seconds = 3600.0;
  limits.progress = [&](const SearchProgress& p) {
    if (p.best_h < best) {
      best = p.best_h;
      last_improvement = p.expanded;
    }
  };
  LazySearch stalled(g.task, gen, nullptr, limits, o);
  ASSERT_EQ(stalled.run(), SearchStatus::NodeLimit);  // FF plateaus on gripper: it stalls
  ASSERT_GE(last_improvement, 0);
  EXPECT_EQ(stalled.statistics().expanded, last_improvement + kStall);
  // Without the limit the same search finds a plan.
  limits.stall_limit = 0;
  LazySearch unlimited(g.task, gen, nullptr, limits, o);
  EXPECT_EQ(unlimited.run(), SearchStatus::Solved);
  EXPECT_GT(unlimited.statistics().expanded, stalled.statistics().expanded);
}

TEST(StallLimit, PortfolioRestartsAStalledFirstSearchBeforeItsExpansionBudget) {
  const Grounded g = ground_text(kCostGripper, cost_gripper_problem(kBalls));
  PlannerOptions o;
  parse_search_algorithm("portfolio", o);
  constexpr std::int64_t kLargeBudget = 1000000;
  o.restart_after_expansions = kLargeBudget;
  o.restart_stall_expansions = 0;
  const PlanResult patient = plan_ground(g.domain, g.problem, g.task, o);
  ASSERT_EQ(patient.status, SearchStatus::Solved);
  EXPECT_EQ(patient.search.restarts, 0);
  o.restart_stall_expansions = 1;
  const PlanResult r = plan_ground(g.domain, g.problem, g.task, o);
  ASSERT_EQ(r.status, SearchStatus::Solved) << to_string(r.status);
  EXPECT_EQ(r.search.restarts, 1);
  EXPECT_NE(r.algorithm.find(" then "), std::string::npos) << r.algorithm;
  const ValidationResult v = validate_steps(g, r);
  EXPECT_TRUE(v.valid) << v.reason;
}

TEST(StallLimit, PortfolioKeepsTheCallersStallLimit) {
  // The first search's stall trigger used to overwrite SearchLimits::stall_limit: with
  // restart_stall_expansions = 0 the caller's limit was gone from the first search, which then
  // ran on to a plan.
  const Grounded g = ground_text(kCostGripper, cost_gripper_problem(kBalls));
  PlannerOptions o;
  parse_search_algorithm("portfolio", o);
  EXPECT_EQ(o.restart_stall_expansions, kDefaultRestartStallExpansions);
  constexpr std::int64_t kLargeBudget = 1000000;
  o.restart_after_expansions = kLargeBudget;
  o.restart_stall_expansions = 0;
  o.limits.stall_limit = 1;
  const PlanResult stopped = plan_ground(g.domain, g.problem, g.task, o);
  // The caller's limit ends the run like its node limit would: no restart, no plan.
  EXPECT_EQ(stopped.status, SearchStatus::NodeLimit) << to_string(stopped.status);
  EXPECT_EQ(stopped.search.restarts, 0);
  EXPECT_LT(stopped.search.expanded, kLargeBudget);
  // A restart trigger below the caller's limit still restarts the first search.
  o.limits.stall_limit = kLargeBudget;
  o.restart_stall_expansions = 1;
  const PlanResult restarted = plan_ground(g.domain, g.problem, g.task, o);
  ASSERT_EQ(restarted.status, SearchStatus::Solved) << to_string(restarted.status);
  EXPECT_EQ(restarted.search.restarts, 1);
  const ValidationResult v = validate_steps(g, restarted);
  EXPECT_TRUE(v.valid) << v.reason;
}

using test::EagerRun;

EagerRun run_eager(const GroundTask& t, bool defer_non_preferred) {
  EagerSearchOptions o;
  o.preferred_operators = true;
  o.defer_non_preferred = defer_non_preferred;
  return test::run_eager_ff(t, o, HeuristicCost::PlusOne);
}

TEST(EagerSearch, DeferringPreferredSuccessorsTooEvaluatesOnlyPoppedStates) {
  const Grounded g = ground_text(kCostGripper, cost_gripper_problem(4));
  EagerSearchOptions o;
  o.defer_non_preferred = true;
  o.defer_preferred = true;
  const EagerRun all = test::run_eager_ff(g.task, o, HeuristicCost::PlusOne);
  ASSERT_EQ(all.status, SearchStatus::Solved);
  const SearchStatistics& s = all.stats;
  // Every evaluated state was popped: expanded, a dead end, or the goal (which is not counted
  // as expanded). Evaluating the preferred successors first evaluates more than that.
  EXPECT_LE(s.evaluated, s.expanded + s.dead_ends + 1);
  EXPECT_GT(s.deferred, 0);
  const EagerRun preferred_first = run_eager(g.task, true);
  EXPECT_GT(preferred_first.stats.evaluated,
            preferred_first.stats.expanded + preferred_first.stats.dead_ends + 1);
  const ValidationResult v = validate_ops(g, all.plan);
  EXPECT_TRUE(v.valid) << v.reason;
}

TEST(EagerSearch, DeferringNonPreferredSuccessorsEvaluatesFewerStates) {
  const Grounded g = ground_text(kCostGripper, cost_gripper_problem(4));
  const EagerRun eager = run_eager(g.task, false);
  const EagerRun deferred = run_eager(g.task, true);
  ASSERT_EQ(eager.status, SearchStatus::Solved);
  ASSERT_EQ(deferred.status, SearchStatus::Solved);
  const ValidationResult ve = validate_ops(g, eager.plan);
  const ValidationResult vd = validate_ops(g, deferred.plan);
  EXPECT_TRUE(ve.valid) << ve.reason;
  EXPECT_TRUE(vd.valid) << vd.reason;
  RecordProperty("evaluated_eager", std::to_string(eager.stats.evaluated));
  RecordProperty("evaluated_deferred", std::to_string(deferred.stats.evaluated));
  EXPECT_EQ(eager.stats.deferred, 0);
  EXPECT_GT(deferred.stats.deferred, 0);
  // Every successor of an expansion is evaluated without deferral; with it only the preferred
  // ones and the deferred states that are popped.
  EXPECT_EQ(eager.stats.evaluated, eager.stats.registered_states);
  EXPECT_LT(deferred.stats.evaluated, eager.stats.evaluated)
      << "deferred " << deferred.stats.deferred << ", expanded " << deferred.stats.expanded
      << " vs " << eager.stats.expanded;
  EXPECT_LT(deferred.stats.evaluated, deferred.stats.registered_states);
  // Deterministic.
  EXPECT_EQ(run_eager(g.task, true).stats.evaluated, deferred.stats.evaluated);
}

TEST(EagerSearch, DeferralNeedsPreferredOperators) {
  // Without preferred operators nothing is "non-preferred": the option changes nothing.
  const Grounded g = ground_text(kCostGripper, cost_gripper_problem(3));
  EagerSearchOptions o;
  o.preferred_operators = false;
  o.defer_non_preferred = true;
  const EagerRun r = test::run_eager_ff(g.task, o, HeuristicCost::PlusOne);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.stats.deferred, 0);
  EXPECT_TRUE(validate_ops(g, r.plan).valid);
}

}  // namespace
}  // namespace attache::symbolic
