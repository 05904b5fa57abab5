// FF heuristic values on tasks small enough to compute h_add and h_FF by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>

#include "planner/symbolic/ff_heuristic.h"
#include "tests/planner/symbolic/search_test_util.h"

namespace attache::symbolic {
namespace {

using test::find_atom;
using test::find_operators;
using test::ground_text;
using test::kRoads;

// a -> b -> c -> d, plus a shortcut a -> c.
const char* kChainProblem = R"(
(define (problem p) (:domain roads)
  (:objects a b c d - place)
  (:init (at a) (road a b) (road b c) (road c d) (road a c))
  (:goal (and (visited b) (visited d))))
)";

double h_of_initial(const GroundTask& t, FFHeuristic& h, std::vector<OperatorId>* pref) {
  StateLayout layout(t);
  const StateBuffer s = make_initial_state(t, &layout);
  return h.evaluate(s.view(), pref);
}

TEST(FFHeuristic, UnitCostValuesAndPreferredOperators) {
  const auto g = ground_text(kRoads, kChainProblem);
  FFHeuristic h(g.task, HeuristicCost::One, nullptr);
  std::vector<OperatorId> pref;
  // h_add: visited b = 1, visited d = 2 (a->c->d). Relaxed plan {a->b, a->c, c->d}: 3.
  EXPECT_DOUBLE_EQ(h_of_initial(g.task, h, &pref), 3.0);
  EXPECT_DOUBLE_EQ(h.last_hadd(), 3.0);
  std::sort(pref.begin(), pref.end());
  std::vector<OperatorId> expected = find_operators(g.task, "(drive a b)");
  const auto ac = find_operators(g.task, "(drive a c)");
  expected.insert(expected.end(), ac.begin(), ac.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(pref, expected);  // (drive c d) is in the relaxed plan but not applicable
}

TEST(FFHeuristic, RelaxedPlanListsEachOperatorOnceWithTheCostOfItsAtom) {
  const auto g = ground_text(kRoads, kChainProblem);
  FFHeuristic h(g.task, HeuristicCost::One, nullptr);
  ASSERT_DOUBLE_EQ(h_of_initial(g.task, h, nullptr), 3.0);
  const std::vector<RelaxedPlanStep>* plan = h.relaxed_plan();
  ASSERT_NE(plan, nullptr);
  // {a->b for (visited b) at 1, a->c for (at c) at 1, c->d for (visited d) at 2}: h_FF's three.
  std::vector<std::pair<std::string, double>> got;
  for (const RelaxedPlanStep& s : *plan) got.emplace_back(g.task.operators[s.op].name, s.cost);
  std::sort(got.begin(), got.end());
  const std::vector<std::pair<std::string, double>> expected{
      {"(drive a b)", 1.0}, {"(drive a c)", 1.0}, {"(drive c d)", 2.0}};
  EXPECT_EQ(got, expected);
  // A goal state has an empty relaxed plan (the previous one is not kept).
  const auto done = ground_text(kRoads, R"(
(define (problem p) (:domain roads)
  (:objects a b - place) (:init (at a) (visited b) (road a b)) (:goal (visited b))))");
  FFHeuristic hd(done.task, HeuristicCost::One, nullptr);
  h_of_initial(done.task, hd, nullptr);
  EXPECT_TRUE(hd.relaxed_plan()->empty());
}

TEST(FFHeuristic, PlusOneCostsAndGoalStateIsZero) {
  const auto g = ground_text(kRoads, kChainProblem);
  FFHeuristic h(g.task, HeuristicCost::PlusOne, nullptr);
  // Unit task costs 1, plus one: every operator costs 2.
  EXPECT_DOUBLE_EQ(h_of_initial(g.task, h, nullptr), 6.0);
  StateLayout layout(g.task);
  StateBuffer s = make_initial_state(g.task, &layout);
  s.set_atom(find_atom(g.task, "(visited b)"));
  s.set_atom(find_atom(g.task, "(visited d)"));
  EXPECT_DOUBLE_EQ(h.evaluate(s.view(), nullptr), 0.0);
}

TEST(FFHeuristic, UnreachableGoalIsDeadEnd) {
  const auto g = ground_text(kRoads, R"(
(define (problem p) (:domain roads)
  (:objects a b c - place)
  (:init (at b) (road a b) (road b c))
  (:goal (visited a)))
)");
  FFHeuristic h(g.task, HeuristicCost::One, nullptr);
  EXPECT_EQ(h_of_initial(g.task, h, nullptr), kInfinity);
}

TEST(FFHeuristic, NegativePreconditionsUseComplementPropositions) {
  // (make-b) needs (not (a)); only (drop-a) makes it false again.
  const auto g = ground_text(R"(
(define (domain neg)
  (:requirements :strips :negative-preconditions)
  (:predicates (a) (b) (c))
  (:action drop-a :parameters () :precondition (c) :effect (not (a)))
  (:action make-c :parameters () :precondition () :effect (c))
  (:action make-b :parameters () :precondition (not (a)) :effect (b)))
)",
                             R"(
(define (problem p) (:domain neg)
  (:init (a))
  (:goal (b)))
)");
  FFHeuristic h(g.task, HeuristicCost::One, nullptr);
  EXPECT_DOUBLE_EQ(h_of_initial(g.task, h, nullptr), 3.0);  // make-c, drop-a, make-b
}

TEST(FFHeuristic, MetricCostsEnterNormalCostType) {
  const auto g = ground_text(R"(
(define (domain costs)
  (:requirements :strips :action-costs)
  (:predicates (a) (b))
  (:functions (total-cost))
  (:action cheap :parameters () :precondition () :effect (and (a) (increase (total-cost) 2)))
  (:action dear :parameters () :precondition () :effect (and (b) (increase (total-cost) 5)))
  (:action via-a :parameters () :precondition (a) :effect (and (b) (increase (total-cost) 1))))
)",
                             R"(
(define (problem p) (:domain costs)
  (:init (= (total-cost) 0))
  (:goal (b))
  (:metric minimize (total-cost)))
)");
  FFHeuristic h(g.task, HeuristicCost::Normal, nullptr);
  EXPECT_DOUBLE_EQ(h_of_initial(g.task, h, nullptr), 3.0);  // cheap (2) + via-a (1) < dear (5)
}

// h_add sums of integral costs are kept in 32-bit scratch while they stay below 2^16; larger
// values must come out exactly as with doubles, whether a single cost is large (the compact
// scratch is never used) or only sums are (the evaluation falls back part-way through).
const char* kCostChain = R"(
(define (domain costchain)
  (:requirements :strips :action-costs)
  (:predicates (a) (b) (c) (d))
  (:functions (total-cost))
  (:action mk-a :parameters () :precondition () :effect (and (a) (increase (total-cost) A)))
  (:action mk-b :parameters () :precondition () :effect (and (b) (increase (total-cost) B)))
  (:action mk-c :parameters () :precondition (and (a) (b))
    :effect (and (c) (increase (total-cost) 1)))
  (:action mk-d :parameters () :precondition (c) :effect (and (d) (increase (total-cost) 2))))
)";
const char* kCostChainProblem = R"(
(define (problem p) (:domain costchain)
  (:init (= (total-cost) 0))
  (:goal (and (d) (a)))
  (:metric minimize (total-cost)))
)";

std::string with_costs(const char* domain, int a, int b) {
  std::string d = domain;
  d.replace(d.find("(total-cost) A)"), 15, "(total-cost) " + std::to_string(a) + ")");
  d.replace(d.find("(total-cost) B)"), 15, "(total-cost) " + std::to_string(b) + ")");
  return d;
}

TEST(FFHeuristic, LargeIntegralCostsAreExact) {
  struct Case {
    int a, b;
  };
  // Small values; one cost beyond 2^16; sums beyond 2^16 from costs below it (evaluated twice:
  // after the fallback the same object must give the same values).
  for (const Case c : {Case{3, 4}, Case{70000, 5}, Case{40000, 50000}}) {
    const std::string domain = with_costs(kCostChain, c.a, c.b);
    const auto g = ground_text(domain.c_str(), kCostChainProblem);
    FFHeuristic h(g.task, HeuristicCost::Normal, nullptr);
    // h_add: a for (a), a + b + 1 + 2 for (d); h_FF: every operator once.
    const double hadd = 2.0 * c.a + c.b + 3.0;
    const double hff = c.a + c.b + 1.0 + 2.0;
    for (int repeat = 0; repeat < 2; ++repeat) {
      EXPECT_DOUBLE_EQ(h_of_initial(g.task, h, nullptr), hff) << c.a << " " << c.b;
      EXPECT_DOUBLE_EQ(h.last_hadd(), hadd) << c.a << " " << c.b;
    }
  }
}

}  // namespace
}  // namespace attache::symbolic
