// Grounding honours the time limit and the cancellation token: a task whose grounding takes
// minutes (a quantifier over four variables evaluated against the static facts for every
// candidate action) stops within 5 % of the limit, stops soon after cancel() from another thread,
// and plan() reports TimedOut/Cancelled without searching.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "planner/symbolic/grounder.h"
#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/planner.h"

namespace attache::symbolic {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// (touch ?o) has one candidate per object; for each, the static part of its precondition is a
// search over all (?w ?x ?y) for a pair of (link ...) facts that does not exist, so reachability
// visits objects^4 bindings (200^4 = 1.6e9: minutes) while holding almost no memory.
const char* kSlowDomain = R"(
(define (domain slow)
  (:requirements :strips :typing :existential-preconditions)
  (:types obj)
  (:predicates (link ?a ?b - obj) (touched ?o - obj))
  (:action touch
    :parameters (?o - obj)
    :precondition (exists (?w ?x ?y - obj) (and (link ?o ?w) (link ?x ?y)))
    :effect (touched ?o)))
)";

constexpr int kSlowObjects = 200;

std::string slow_problem() {
  std::ostringstream p;
  p << "(define (problem slow-p) (:domain slow) (:objects";
  for (int i = 0; i < kSlowObjects; ++i) p << " o" << i;
  p << " - obj) (:init) (:goal (touched o0)))";
  return p.str();
}

struct SlowTask {
  std::vector<Warning> warnings;
  Domain domain = parse_domain(kSlowDomain, "slow.pddl", warnings);
  Problem problem = parse_problem(slow_problem(), "slow-p.pddl", domain, warnings);
};

constexpr double kTolerance = 0.05;  // the issue's bound: within 5 % of the limit

TEST(GroundingLimits, TimeLimitStopsSlowGroundingWithinFivePercent) {
  SlowTask t;
  constexpr double kLimit = 2.0;
  GroundTask task;
  GroundingStats stats;
  const auto t0 = Clock::now();
  const GroundingStatus s = ground(t.domain, t.problem, t.warnings,
                                   GroundingLimits::from_now(kLimit, nullptr), task, &stats);
  const double elapsed = seconds_since(t0);
  EXPECT_EQ(s, GroundingStatus::TimedOut);
  EXPECT_GE(elapsed, kLimit);
  EXPECT_LE(elapsed, kLimit * (1.0 + kTolerance));
  EXPECT_EQ(task.num_operators(), 0);
  // The deadline starts at from_now(), before ground() starts its own clock, so the reported
  // grounding time may fall a few microseconds short of the limit; it must still account for
  // nearly all of it and never exceed what the caller measured.
  EXPECT_GE(stats.seconds, kLimit * (1.0 - kTolerance));
  EXPECT_LE(stats.seconds, elapsed);
}

TEST(GroundingLimits, CancelFromAnotherThreadStopsGrounding) {
  SlowTask t;
  CancellationToken token;
  constexpr double kCancelAfter = 0.5;
  constexpr double kMaxReaction = 0.05;
  GroundTask task;
  Clock::time_point cancelled_at;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::duration<double>(kCancelAfter));
    cancelled_at = Clock::now();
    token.cancel();
  });
  // A time limit far beyond the test's: only the token can stop it.
  const GroundingStatus s =
      ground(t.domain, t.problem, t.warnings, GroundingLimits::from_now(600.0, &token), task);
  const auto returned = Clock::now();
  canceller.join();
  EXPECT_EQ(s, GroundingStatus::Cancelled);
  EXPECT_LE(std::chrono::duration<double>(returned - cancelled_at).count(), kMaxReaction);
}

TEST(GroundingLimits, PlanReportsTimeOutAndCancelWithoutSearching) {
  SlowTask t;
  PlannerOptions o;
  constexpr double kLimit = 1.0;
  o.limits.time_limit_seconds = kLimit;
  const auto t0 = Clock::now();
  const PlanResult r = plan(t.domain, t.problem, o);
  const double elapsed = seconds_since(t0);
  EXPECT_EQ(r.status, SearchStatus::TimedOut);
  EXPECT_LE(elapsed, kLimit * (1.0 + kTolerance));
  EXPECT_EQ(r.search.expanded, 0);
  EXPECT_TRUE(r.steps.empty());
  // As above: the deadline starts before grounding's own clock.
  EXPECT_GE(r.grounding_seconds, kLimit * (1.0 - kTolerance));
  EXPECT_LE(r.grounding_seconds, elapsed);

  CancellationToken token;
  token.cancel();
  PlannerOptions c;
  c.limits.cancel = &token;
  const PlanResult rc = plan(t.domain, t.problem, c);
  EXPECT_EQ(rc.status, SearchStatus::Cancelled);
  EXPECT_LT(rc.grounding_seconds, kLimit);
}

TEST(GroundingLimits, GenerousLimitsGroundExactlyAsWithout) {
  std::vector<Warning> w;
  const Domain d = parse_domain(kSlowDomain, "slow.pddl", w);
  // Five objects: 5^4 bindings per candidate, instantaneous; (link o0 o1) makes touch o0 valid.
  const Problem p = parse_problem(
      "(define (problem q) (:domain slow) (:objects o0 o1 o2 o3 o4 - obj)"
      " (:init (link o0 o1)) (:goal (touched o0)))",
      "q.pddl", d, w);
  CancellationToken token;
  GroundTask limited;
  ASSERT_EQ(ground(d, p, w, GroundingLimits::from_now(60.0, &token), limited),
            GroundingStatus::Complete);
  const GroundTask plain = ground(d, p, w);
  ASSERT_EQ(limited.num_operators(), plain.num_operators());
  ASSERT_EQ(plain.num_operators(), 1);
  EXPECT_EQ(limited.operators[0].name, "(touch o0)");
  EXPECT_EQ(limited.num_atoms(), plain.num_atoms());
}

}  // namespace
}  // namespace attache::symbolic
