// Determinism and resource bounds of the symbolic planner (issue 8): the same task gives a
// byte-identical plan on every run and from concurrent threads (what `batch --jobs N` does), the
// time limit holds within 5 %, and cancellation stops the search promptly.
//
// The task is an n-bit binary counter in plain STRIPS: bit i can be set only when every lower bit
// is set, and setting it clears them. All 2^n states are reachable and the only plan has 2^n - 1
// steps, so small n gives a long deterministic plan and large n a search that cannot finish.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/planner.h"
#include "tests/robustness/counter_task.h"

namespace attache::symbolic {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kTimeLimitTolerance = 0.05;  // the bound: within 5 %

using test::counter_domain;
using test::counter_problem;

struct Task {
  explicit Task(int bits)
      : domain(parse_domain(counter_domain(bits), "counter.pddl", warnings)),
        problem(parse_problem(counter_problem(bits), "count.pddl", domain, warnings)) {}
  std::vector<Warning> warnings;
  Domain domain;
  Problem problem;
};

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

TEST(SearchDeterminism, SameTaskGivesByteIdenticalPlans) {
  constexpr int kBits = 7;
  const Task task(kBits);
  for (const char* search : {"lazy-gbfs", "gbfs", "wastar:2"}) {
    SCOPED_TRACE(search);
    PlannerOptions options;
    parse_search_algorithm(search, options);
    const PlanResult first = plan(task.domain, task.problem, options);
    ASSERT_EQ(first.status, SearchStatus::Solved);
    ASSERT_EQ(first.steps.size(), (1u << kBits) - 1);
    const std::string reference = format_ipc_plan(first);
    for (int run = 0; run < 2; ++run) {
      const PlanResult again = plan(task.domain, task.problem, options);
      EXPECT_EQ(format_ipc_plan(again), reference);
      EXPECT_EQ(again.search.expanded, first.search.expanded);
      EXPECT_EQ(again.search.generated, first.search.generated);
    }
  }
}

TEST(SearchDeterminism, ConcurrentRunsGiveTheSamePlanAsASequentialOne) {
  // batch --jobs N plans tasks on N threads; each must give what a lone run gives.
  constexpr int kBits = 7;
  constexpr int kJobs = 4;
  const Task task(kBits);
  const PlannerOptions options;
  const std::string reference = format_ipc_plan(plan(task.domain, task.problem, options));
  std::vector<std::future<std::string>> jobs;
  for (int j = 0; j < kJobs; ++j)
    jobs.push_back(std::async(std::launch::async, [&] {
      return format_ipc_plan(plan(task.domain, task.problem, options));
    }));
  for (auto& job : jobs) EXPECT_EQ(job.get(), reference);
}

TEST(SearchBounds, TimeLimitIsHonouredWithinFivePercent) {
  constexpr int kBits = 26;  // 2^26 states: no search on this machine finishes in seconds
  constexpr double kLimit = 1.5;
  const Task task(kBits);
  PlannerOptions options;
  options.limits.time_limit_seconds = kLimit;
  const auto t0 = Clock::now();
  const PlanResult r = plan(task.domain, task.problem, options);
  const double elapsed = seconds_since(t0);
  EXPECT_EQ(r.status, SearchStatus::TimedOut);
  EXPECT_TRUE(r.steps.empty());
  EXPECT_LE(elapsed, kLimit * (1 + kTimeLimitTolerance)) << "wall time " << elapsed << " s";
  EXPECT_GE(elapsed, kLimit * (1 - kTimeLimitTolerance)) << "stopped early: " << elapsed << " s";
  EXPECT_LE(r.total_seconds, kLimit * (1 + kTimeLimitTolerance));
}

TEST(SearchBounds, CancellationStopsTheSearchPromptly) {
  constexpr int kBits = 26;
  constexpr double kCancelAfter = 0.5;
  constexpr double kMaxReaction = 0.1;  // seconds from cancel() to plan() returning
  const Task task(kBits);
  CancellationToken token;
  PlannerOptions options;
  options.limits.cancel = &token;
  options.limits.time_limit_seconds = 30;  // a backstop only
  Clock::time_point cancelled_at;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::duration<double>(kCancelAfter));
    cancelled_at = Clock::now();
    token.cancel();
  });
  const PlanResult r = plan(task.domain, task.problem, options);
  const auto returned_at = Clock::now();
  canceller.join();
  EXPECT_EQ(r.status, SearchStatus::Cancelled);
  EXPECT_LE(std::chrono::duration<double>(returned_at - cancelled_at).count(), kMaxReaction);
}

TEST(SearchBounds, NodeLimitIsExact) {
  constexpr int kBits = 26;
  constexpr std::int64_t kNodes = 300;
  const Task task(kBits);
  PlannerOptions options;
  options.limits.node_limit = kNodes;
  const PlanResult r = plan(task.domain, task.problem, options);
  EXPECT_EQ(r.status, SearchStatus::NodeLimit);
  EXPECT_LE(r.search.expanded, kNodes);
}

}  // namespace
}  // namespace attache::symbolic
