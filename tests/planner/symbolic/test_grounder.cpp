// Grounding: relaxed reachability prunes unreachable atoms and actions, static facts fold away,
// ADL constructs expand, metrics become operator costs, durative actions get their phases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "tests/planner/symbolic/search_test_util.h"

namespace attache::symbolic {
namespace {

using test::find_atom;
using test::find_operators;
using test::ground_text;
using test::kRoads;

TEST(Grounder, ReachabilityPrunesUnreachablePlacesAndStaticRoads) {
  // d is connected to nothing reachable from a: no atom or operator mentions it.
  const auto g = ground_text(kRoads, R"(
(define (problem p) (:domain roads)
  (:objects a b c d - place)
  (:init (at a) (road a b) (road b c) (road d a))
  (:goal (visited c)))
)");
  const GroundTask& t = g.task;
  EXPECT_GE(find_atom(t, "(at a)"), 0);
  EXPECT_GE(find_atom(t, "(visited c)"), 0);
  EXPECT_EQ(find_atom(t, "(at d)"), -1);
  // (at c) is reachable but no condition or goal mentions it (no road leaves c): without
  // modules, nothing can observe it, so it is not a state variable.
  EXPECT_EQ(find_atom(t, "(at c)"), -1);
  EXPECT_EQ(g.stats.reachable_atoms, 5);  // (at a) (at b) (at c) (visited b) (visited c)
  // (road ...) is static: folded into the operators, not a state atom.
  EXPECT_EQ(find_atom(t, "(road a b)"), -1);
  EXPECT_EQ(find_operators(t, "(drive a b)").size(), 1u);
  EXPECT_EQ(find_operators(t, "(drive b c)").size(), 1u);
  EXPECT_TRUE(find_operators(t, "(drive d a)").empty());  // (at d) is unreachable
  EXPECT_TRUE(find_operators(t, "(drive a c)").empty());  // no road
  EXPECT_EQ(t.num_operators(), 2);
  // Static atoms remain visible to module callbacks through the fact table.
  EXPECT_EQ(t.find_fact({g.domain.find_predicate("road"), {0, 1}}).kind,
            FactInfo::Kind::StaticTrue);
  EXPECT_EQ(t.cost_kind, CostKind::Unit);
}

TEST(Grounder, AdlQuantifiersConditionalEffectsAndDisjunctions) {
  const auto g = ground_text(R"(
(define (domain adl)
  (:requirements :adl)
  (:types room)
  (:predicates (lit ?r - room) (open ?r - room) (alarm))
  (:action switch-all
    :parameters ()
    :precondition (exists (?r - room) (open ?r))
    :effect (forall (?r - room) (when (open ?r) (lit ?r))))
  (:action open-door
    :parameters (?r - room)
    :precondition (or (not (open ?r)) (alarm))
    :effect (open ?r)))
)",
                             R"(
(define (problem p) (:domain adl)
  (:objects r1 r2 - room)
  (:init)
  (:goal (and (lit r1) (lit r2))))
)");
  const GroundTask& t = g.task;
  // (alarm) is never added: statically false, so the disjunction keeps one disjunct each.
  EXPECT_EQ(find_operators(t, "(open-door r1)").size(), 1u);
  const auto sw = find_operators(t, "(switch-all)");
  // exists over two rooms: one operator per disjunct.
  ASSERT_EQ(sw.size(), 2u);
  const GroundOperator& op = t.operators[sw[0]];
  EXPECT_EQ(op.start.conditional.size(), 2u);
  EXPECT_TRUE(op.start.unconditional.add.empty());
  EXPECT_EQ(op.pre_pos.size(), 1u);
  EXPECT_EQ(find_atom(t, "(alarm)"), -1);
}

TEST(Grounder, TotalCostMetricBecomesOperatorCostAndLeavesTheState) {
  const auto g = ground_text(R"(
(define (domain costs)
  (:requirements :strips :action-costs)
  (:predicates (a) (b))
  (:functions (total-cost) (price))
  (:action make-a :parameters () :precondition () :effect (and (a) (increase (total-cost) 3)))
  (:action make-b :parameters () :precondition (a)
    :effect (and (b) (increase (total-cost) (price)))))
)",
                             R"(
(define (problem p) (:domain costs)
  (:init (= (total-cost) 0) (= (price) 7))
  (:goal (b))
  (:metric minimize (total-cost)))
)");
  const GroundTask& t = g.task;
  EXPECT_EQ(t.cost_kind, CostKind::Metric);
  EXPECT_EQ(t.num_fluents(), 0);  // total-cost is only accumulated, price is static
  ASSERT_EQ(find_operators(t, "(make-a)").size(), 1u);
  EXPECT_DOUBLE_EQ(t.operators[find_operators(t, "(make-a)")[0]].cost.constant_value(), 3.0);
  EXPECT_DOUBLE_EQ(t.operators[find_operators(t, "(make-b)")[0]].cost.constant_value(), 7.0);
}

TEST(Grounder, DurativeActionPhasesAndDurations) {
  const auto g = ground_text(R"(
(define (domain dur)
  (:requirements :durative-actions :typing :fluents)
  (:types loc)
  (:predicates (at ?l - loc) (road ?a ?b - loc) (moving))
  (:functions (dist ?a ?b - loc) (fuel))
  (:durative-action drive
    :parameters (?a ?b - loc)
    :duration (= ?duration (dist ?a ?b))
    :condition (and (at start (at ?a)) (at start (road ?a ?b)) (over all (moving))
                    (at start (>= (fuel) (dist ?a ?b))))
    :effect (and (at start (not (at ?a))) (at start (moving)) (at end (not (moving)))
                 (at end (at ?b)) (at end (decrease (fuel) (dist ?a ?b))))))
)",
                             R"(
(define (problem p) (:domain dur)
  (:objects x y - loc)
  (:init (at x) (road x y) (= (dist x y) 4) (= (fuel) 10))
  (:goal (at y))
  (:metric minimize (total-time)))
)");
  const GroundTask& t = g.task;
  EXPECT_TRUE(t.has_durative);
  EXPECT_EQ(t.cost_kind, CostKind::TotalTime);
  const auto d = find_operators(t, "(drive x y)");
  ASSERT_EQ(d.size(), 1u);
  const GroundOperator& op = t.operators[d[0]];
  EXPECT_TRUE(op.durative);
  ASSERT_TRUE(op.duration.is_constant());
  EXPECT_DOUBLE_EQ(op.duration.constant_value(), 4.0);
  // (moving) over all is provided by the start effect: not a precondition.
  EXPECT_EQ(std::count(op.pre_pos.begin(), op.pre_pos.end(), find_atom(t, "(moving)")), 0);
  EXPECT_EQ(op.start.check.numeric.size(), 1u);  // fuel >= 4
  EXPECT_EQ(op.end.unconditional.numeric.size(), 1u);
  EXPECT_EQ(t.num_fluents(), 1);  // (fuel)
}

TEST(Grounder, UnsatisfiableGoalAfterGroundingGivesNoGoalOperator) {
  const auto g = ground_text(kRoads, R"(
(define (problem p) (:domain roads)
  (:objects a b c - place)
  (:init (at a) (road a b))
  (:goal (or (visited c) (at c))))
)");
  // Neither disjunct is reachable: the artificial goal atom has no achiever.
  EXPECT_EQ(g.task.goal_pos.size(), 1u);
  for (const GroundOperator& op : g.task.operators) EXPECT_FALSE(op.artificial);
}

// A lock as in transport's (ready-loading ?v): deleted at start, re-added at end.
const char* kLock = R"(
(define (domain lock)
  (:requirements :strips :typing :durative-actions)
  (:types robot item)
  (:predicates (free ?r - robot) (held ?i - item) (done ?i - item))
  (:durative-action work
    :parameters (?r - robot ?i - item)
    :duration (= ?duration 2)
    :condition (and (at start (free ?r)) (at start (held ?i)))
    :effect (and (at start (not (free ?r))) (at end (free ?r)) (at end (done ?i))))
  (:durative-action grab
    :parameters (?r - robot ?i - item)
    :duration (= ?duration 1)
    :condition (and (at start (free ?r)) %s)
    :effect (and (at start (not (free ?r))) (at end (free ?r)) (at end (held ?i)))))
)";

const char* kLockProblem = R"(
(define (problem p) (:domain lock)
  (:objects r1 - robot i1 i2 - item)
  (:init (free r1))
  (:goal (and (done i1) (done i2))))
)";

std::string lock_domain(const char* grab_extra) {
  char buf[2048];
  std::snprintf(buf, sizeof buf, kLock, grab_extra);
  return buf;
}

TEST(Grounder, LockDeletedAtStartAndReaddedAtEndIsStaticUnderSequentialSemantics) {
  // No state between two sequential actions has (free r1) false, and nothing inside an action
  // looks at it: it is static true and leaves the state and the preconditions.
  const auto g = ground_text(lock_domain(""), kLockProblem);
  EXPECT_EQ(find_atom(g.task, "(free r1)"), -1);
  const auto work = find_operators(g.task, "(work r1 i1)");
  ASSERT_EQ(work.size(), 1u);
  EXPECT_EQ(g.task.operators[work[0]].pre_pos.size(), 1u);  // (held i1) only
  EXPECT_GE(find_atom(g.task, "(held i1)"), 0);
}

TEST(Grounder, LockStaysAStateAtomWhenTheActionLooksAtItInBetween) {
  // grab's at-end condition sees the state after its own start effects, where (free r1) is
  // false, so grab can never be applied: folding the lock to true would make it applicable.
  const auto g = ground_text(lock_domain("(at end (free ?r))"), kLockProblem);
  EXPECT_GE(find_atom(g.task, "(free r1)"), 0);
  // And an over-all condition of the negation is satisfiable only inside the action.
  const auto h = ground_text(lock_domain("(over all (not (free ?r)))"), kLockProblem);
  EXPECT_GE(find_atom(h.task, "(free r1)"), 0);
  EXPECT_FALSE(find_operators(h.task, "(grab r1 i1)").empty());
}

}  // namespace
}  // namespace attache::symbolic
