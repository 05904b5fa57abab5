// TFD/M's own PDDL/M benchmarks (../shared/benchmarks/tfd-modular): solve instances with the
// planner and the test modules (tests/planner/modules, behaviour from that folder's README), then
// check every plan with the independent validator after a round trip through the IPC format —
// exactly what `attache-cli plan D P | attache-cli validate D P -` does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/plan_reader.h"
#include "planner/symbolic/plan_validator.h"
#include "planner/symbolic/planner.h"
#include "tests/planner/symbolic/pddl_test_util.h"

namespace attache::symbolic {
namespace {

/// Per instance; these solve in well under a second on the 2-core CI machine.
constexpr double kTimeLimitSeconds = 30.0;

struct Instance {
  const char* folder;
  const char* domain;
  const char* problem;
};

struct Solved {
  PlanResult result;
  ValidationResult validation;
  std::string plan_text;
};

Solved solve_and_validate(const std::string& dir, const Instance& in,
                          PlannerOptions options = PlannerOptions{}) {
  const std::string base = dir + "/tfd-modular/" + in.folder + "/";
  std::vector<Warning> w;
  const Domain domain = parse_domain_file(base + in.domain, w);
  const Problem problem = parse_problem_file(base + in.problem, domain, w);
  if (options.limits.time_limit_seconds <= 0) options.limits.time_limit_seconds = kTimeLimitSeconds;
  options.module_path = ModuleSearchPath{{ATTACHE_TEST_MODULE_DIR}, false};
  Solved s;
  s.result = plan(domain, problem, options);
  if (s.result.status != SearchStatus::Solved) return s;
  s.plan_text = format_ipc_plan(s.result);
  const Plan plan = read_plan(s.plan_text, "plan.txt", domain, problem);
  // A runtime of its own: the validator must not lean on the planner's module cache.
  ModuleRuntime modules(domain, problem, options.module_path);
  modules.init();
  s.validation = PlanValidator(domain, problem, &modules).validate(plan);
  return s;
}

PlannerOptions portfolio() {
  PlannerOptions o;
  parse_search_algorithm("portfolio", o);  // what `attache-cli plan` runs
  return o;
}

class TfdModular : public ::testing::TestWithParam<Instance> {};

TEST_P(TfdModular, SolvedAndValid) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  const Instance& in = GetParam();
  const Solved s = solve_and_validate(dir, in, portfolio());
  ASSERT_EQ(s.result.status, SearchStatus::Solved)
      << in.folder << "/" << in.problem << ": " << to_string(s.result.status);
  EXPECT_TRUE(s.validation.valid) << s.validation.reason << "\n" << s.plan_text;
  EXPECT_EQ(s.validation.steps_applied, s.result.steps.size());
  EXPECT_NEAR(s.validation.makespan, s.result.makespan,
              kDefaultTimeTolerance * s.result.steps.size());
  EXPECT_TRUE(s.validation.warnings.empty());
}

const Instance kInstances[] = {
    {"modules-test", "domain-modules.pddl", "p00.pddl"},
    {"modules-test", "domain-modules.pddl", "p01.pddl"},
    {"modules-test", "domain-modules.pddl", "p05.pddl"},
    {"costtest", "domain_cost.pddl", "p01.pddl"},
    {"transport-modules", "domain.pddl", "p01.pddl"},
    {"transport-modules", "domain.pddl", "p02.pddl"},
    {"transport-modules", "domain.pddl", "p03.pddl"},
    {"crewplanning-modules", "domain-modules.pddl", "p01.pddl"},
    {"crewplanning-modules", "domain-modules.pddl", "p02.pddl"},
    {"crewplanning-modules", "domain-modules.pddl", "p03.pddl"},
};

INSTANTIATE_TEST_SUITE_P(Benchmarks, TfdModular, ::testing::ValuesIn(kInstances),
                         [](const auto& info) {
                           std::string n =
                               std::string(info.param.folder) + "_" + info.param.problem;
                           for (char& c : n) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

/// Every instance of every folder: what `plan | validate` gives a user. Prints one line per
/// instance (the figures in docs/benchmarks.md come from this test's output).
/// Takes ~10 min on the 2-core machine (30 s limit per instance, ~10 time-outs), so it runs only
/// with ATTACHE_TFDM_ALL=1:
///   ATTACHE_TFDM_ALL=1 <build>/tests/planner/symbolic/test_symbolic_tfd_modular \
///     --gtest_filter='TfdModularAll*'
TEST(TfdModularAll, EveryPlanFoundIsValid) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  if (!std::getenv("ATTACHE_TFDM_ALL")) {
    GTEST_SKIP() << "the full tfd-modular table takes ~10 min; set ATTACHE_TFDM_ALL=1 to run it";
  }
  const std::pair<const char*, const char*> sets[] = {
      {"modules-test", "domain-modules.pddl"},
      {"costtest", "domain_cost.pddl"},
      {"transport-modules", "domain.pddl"},
      {"crewplanning-modules", "domain-modules.pddl"}};
  int solved = 0;
  int total = 0;
  for (const auto& [folder, domain] : sets) {
    std::vector<std::string> problems;
    for (const auto& e : std::filesystem::directory_iterator(dir + "/tfd-modular/" + folder)) {
      const std::string name = e.path().filename().string();
      if (name != domain && e.path().extension() == ".pddl") problems.push_back(name);
    }
    std::sort(problems.begin(), problems.end());
    for (const std::string& p : problems) {
      const Solved s = solve_and_validate(dir, {folder, domain, p.c_str()}, portfolio());
      ++total;
      std::printf("%-22s %s  %-10s steps %3zu  makespan %9.3f  expanded %7lld  %.3f s\n", folder,
                  p.c_str(), to_string(s.result.status), s.result.steps.size(), s.result.makespan,
                  static_cast<long long>(s.result.search.expanded), s.result.total_seconds);
      if (s.result.status != SearchStatus::Solved) continue;
      ++solved;
      EXPECT_TRUE(s.validation.valid) << folder << "/" << p << ": " << s.validation.reason;
    }
  }
  std::printf("solved %d of %d\n", solved, total);
  EXPECT_GT(solved, 0);
}

TEST(TfdModularPortfolio, DeadEndHeavyCrewPlanningDropsTheGoalCount) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  // Half of crew planning's states are FF dead ends: the portfolio must drop the goal count and
  // restart eagerly with the preferred operators, which solves p06; the goal-count alternation
  // and the lazy restart without preferred operators do not within 30 s.
  const Solved crew =
      solve_and_validate(dir, {"crewplanning-modules", "domain-modules.pddl", "p06.pddl"});
  ASSERT_EQ(crew.result.status, SearchStatus::Solved) << to_string(crew.result.status);
  EXPECT_TRUE(crew.validation.valid) << crew.validation.reason;
  EXPECT_EQ(crew.result.search.retired_heuristics, 1);
  EXPECT_GT(crew.result.search.dead_ends, crew.result.search.evaluated / 4);
  // Transport has no dead ends: both heuristics stay.
  const Solved transport =
      solve_and_validate(dir, {"transport-modules", "domain.pddl", "p03.pddl"});
  ASSERT_EQ(transport.result.status, SearchStatus::Solved);
  EXPECT_EQ(transport.result.search.retired_heuristics, 0);
}

TEST(TfdModularPortfolio, DeadEndHeavyPegSolitaireRestartsEager) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  // Peg solitaire p29: half of the evaluated boards are FF dead ends, and the counters of
  // countIt keep boards reached by different jump orders apart. Lazy search pops the dead ends
  // it queued under their parents' values (FF alone did not solve it in 200 000 expansions);
  // the eager restart evaluates successors before queueing them (~16 000 expansions).
  const Solved s =
      solve_and_validate(dir, {"modules-test", "domain-modules.pddl", "p29.pddl"}, portfolio());
  ASSERT_EQ(s.result.status, SearchStatus::Solved) << to_string(s.result.status);
  EXPECT_TRUE(s.validation.valid) << s.validation.reason;
  EXPECT_EQ(s.result.steps.size(), 27u);  // 28 pegs, one left
  EXPECT_EQ(s.result.search.restarts, 1);
  EXPECT_EQ(s.result.search.retired_heuristics, 1);
  EXPECT_NE(s.result.algorithm.find("then gbfs(ff,goalcount)"), std::string::npos)
      << s.result.algorithm;
  // Novel boards are mostly dead: the dead-end restart keeps FF and the goal count only.
  EXPECT_EQ(s.result.algorithm.find("+novelty"), std::string::npos) << s.result.algorithm;
  EXPECT_EQ(s.result.algorithm.find("+deferred"), std::string::npos) << s.result.algorithm;
}

TEST(TfdModularPortfolio, PlateauRestartAlternatesTheNoveltyList) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  // Transport has no dead ends FF sees, so a first search that runs out of its budget stalled on
  // plateaus; its eager restart adds the novelty list and evaluates only preferred successors
  // before queueing them (what solves p24-p27 there).
  PlannerOptions o = portfolio();
  o.restart_after_expansions = 50;
  o.improve_min_expansions = 0;
  o.improve_fraction = 0.0;  // no second search: this test is about the restart
  const Solved s = solve_and_validate(dir, {"transport-modules", "domain.pddl", "p05.pddl"}, o);
  ASSERT_EQ(s.result.status, SearchStatus::Solved) << to_string(s.result.status);
  EXPECT_TRUE(s.validation.valid) << s.validation.reason;
  EXPECT_EQ(s.result.search.restarts, 1);
  EXPECT_EQ(s.result.search.retired_heuristics, 0);
  EXPECT_NE(s.result.algorithm.find("then gbfs(ff-unit,goalcount)+novelty+deferred"),
            std::string::npos)
      << s.result.algorithm;
  // Without plateau_restart the same restart is plain eager.
  o.plateau_restart = false;
  const Solved plain = solve_and_validate(dir, {"transport-modules", "domain.pddl", "p05.pddl"}, o);
  ASSERT_EQ(plain.result.status, SearchStatus::Solved) << to_string(plain.result.status);
  EXPECT_EQ(plain.result.algorithm.find("+novelty"), std::string::npos) << plain.result.algorithm;
  EXPECT_EQ(plain.result.algorithm.find("+deferred"), std::string::npos) << plain.result.algorithm;
}

TEST(TfdModularPortfolio, LookaheadRestartSolvesTransportP29) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  // p29 was not solved in 30 s of CPU before the lookahead: the plateau restart alone needed
  // ~100 000 expansions (docs/pddl.md). With it the restart takes ~170, so a node limit far below
  // that is what this test holds the restart to; the first search is cut short so that the test
  // runs in about a second. How the lookahead compares with the same restart without it is
  // checked in the repository's own tests, on a generated transport task where the restart
  // without it still finishes (test_lookahead.cpp, Lookahead.PlateauRestart...); whether the
  // restart without the lookahead fails p29 at some bound is not what this test is about.
  constexpr std::int64_t kShortFirstSearch = 50;
  constexpr std::int64_t kExpansionBound = 2000;
  PlannerOptions o = portfolio();
  o.restart_after_expansions = kShortFirstSearch;
  o.limits.node_limit = kExpansionBound;
  const Instance p29{"transport-modules", "domain.pddl", "p29.pddl"};
  const Solved s = solve_and_validate(dir, p29, o);
  ASSERT_EQ(s.result.status, SearchStatus::Solved)
      << to_string(s.result.status) << " within " << kExpansionBound << " expansions";
  EXPECT_TRUE(s.validation.valid) << s.validation.reason;
  EXPECT_EQ(s.validation.steps_applied, s.result.steps.size());
  EXPECT_EQ(s.result.search.restarts, 1);
  EXPECT_EQ(s.result.search.expanded - s.result.solving_expanded, kShortFirstSearch);
  EXPECT_NE(s.result.algorithm.find("then gbfs(ff-unit,goalcount)+novelty+deferred(all)+lookahead"),
            std::string::npos)
      << s.result.algorithm;
  EXPECT_GT(s.result.search.lookahead_states, 0);
  RecordProperty("restart_expanded", std::to_string(s.result.solving_expanded));
}

TEST(TfdModularPortfolio, UnitCostSearchFirstSolvesCrewPlanningTheCostSearchDoesNot) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  // Durations 1..1440 as costs make cost-sensitive FF prefer cheap actions into dead ends: with
  // it, p07 is not solved in 5 000 expansions (it was not in 400 000); counting actions, about
  // 1 000 suffice, plus the bounded cost-sensitive search for a cheaper plan.
  const Instance p07{"crewplanning-modules", "domain-modules.pddl", "p07.pddl"};
  PlannerOptions cost_only;
  cost_only.limits.node_limit = 5000;
  EXPECT_EQ(solve_and_validate(dir, p07, cost_only).result.status, SearchStatus::NodeLimit);
  PlannerOptions o = portfolio();
  o.limits.node_limit = 5000;
  const Solved s = solve_and_validate(dir, p07, o);
  ASSERT_EQ(s.result.status, SearchStatus::Solved) << to_string(s.result.status);
  EXPECT_TRUE(s.validation.valid) << s.validation.reason;
  EXPECT_EQ(s.result.algorithm.rfind("lazy-gbfs(ff-unit,goalcount)", 0), 0u) << s.result.algorithm;
}

TEST(TfdModularPortfolio, CostSearchAfterTheUnitCostPlanFindsTheCheaperRoute) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  // costtest: counting actions, the direct drive l1 -> l3 (one step, 42) is best; the
  // cost-sensitive second search finds the route via l2 (two steps, 10 + 10).
  const Solved s =
      solve_and_validate(dir, {"costtest", "domain_cost.pddl", "p01.pddl"}, portfolio());
  ASSERT_EQ(s.result.status, SearchStatus::Solved);
  EXPECT_TRUE(s.validation.valid) << s.validation.reason;
  EXPECT_DOUBLE_EQ(s.result.makespan, 20.0);
  EXPECT_NE(s.result.algorithm.find("improved by lazy-gbfs(ff,goalcount)"), std::string::npos)
      << s.result.algorithm;
}

TEST(TfdModularPortfolio, EagerRestartSolvesTwoCrewCrewPlanning) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  // p16 (two crew members, 21 payload activities): lazy search with unit-cost FF and the goal
  // count pops runs of dead ends (not solved in 230 000 expansions); the eager restart, which
  // evaluates successors before queueing them, needs about a hundred.
  // The pair dead-end check (next test) lets the first search solve it; without it the
  // restart is what does.
  PlannerOptions o = portfolio();
  o.pair_dead_end_check = false;
  o.restart_after_expansions = 2000;
  o.improve_min_expansions = 0;
  o.improve_fraction = 0.0;  // no second search: this test is about the first plan
  const Solved s =
      solve_and_validate(dir, {"crewplanning-modules", "domain-modules.pddl", "p16.pddl"}, o);
  ASSERT_EQ(s.result.status, SearchStatus::Solved) << to_string(s.result.status);
  EXPECT_TRUE(s.validation.valid) << s.validation.reason;
  EXPECT_EQ(s.result.search.restarts, 1);
  EXPECT_NE(s.result.algorithm.find("then gbfs(ff-unit,goalcount)"), std::string::npos)
      << s.result.algorithm;
  EXPECT_LT(s.result.search.expanded, 2000 + 1000);
}

TEST(TfdModularPortfolio, PairDeadEndsLetTheFirstSearchSolveCrewPlanning) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  // p18 and p21 (two crew members, three days): a crew member who sleeps before the day's
  // medical conference is a dead end FF's relaxation misses (waking up is only possible on the
  // next day); without the pair check the lazy search runs into such a state after ~130
  // expansions and did not leave its subtree in 220 000 expansions / 30 s of CPU.
  for (const char* problem : {"p18.pddl", "p21.pddl"}) {
    PlannerOptions with = portfolio();
    with.improve_min_expansions = 0;
    with.improve_fraction = 0.0;
    const Solved s =
        solve_and_validate(dir, {"crewplanning-modules", "domain-modules.pddl", problem}, with);
    ASSERT_EQ(s.result.status, SearchStatus::Solved) << problem;
    EXPECT_TRUE(s.validation.valid) << problem << ": " << s.validation.reason;
    EXPECT_EQ(s.result.search.restarts, 0) << problem;
    EXPECT_LT(s.result.search.expanded, 2000) << problem;

    PlannerOptions without = with;
    without.pair_dead_end_check = false;
    without.restart_after_expansions = 0;
    without.limits.node_limit = 5000;
    const Solved w =
        solve_and_validate(dir, {"crewplanning-modules", "domain-modules.pddl", problem}, without);
    EXPECT_NE(w.result.status, SearchStatus::Solved)
        << problem << " solved without the pair check: the test no longer shows its effect";
  }
}

TEST(TfdModularModules, EffectModulesCountWhatTheyDid) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  // Peg solitaire: countIt adds 1 to (stepped-on ?to) for every jump onto ?to, so the counts
  // in the final state sum to the number of jumps.
  const Solved peg = solve_and_validate(dir, {"modules-test", "domain-modules.pddl", "p01.pddl"});
  ASSERT_TRUE(peg.validation.valid) << peg.validation.reason;
  double stepped = 0.0;
  for (const auto& [key, v] : peg.validation.final_state.fluents()) stepped += v;
  EXPECT_DOUBLE_EQ(stepped, static_cast<double>(peg.result.steps.size()));
  // Crew planning: effectCall increments the 0-ary (effectsCalled) once per call.
  const Solved crew =
      solve_and_validate(dir, {"crewplanning-modules", "domain-modules.pddl", "p01.pddl"});
  ASSERT_TRUE(crew.validation.valid) << crew.validation.reason;
  double calls = -1.0;
  for (const auto& [key, v] : crew.validation.final_state.fluents()) {
    if (key.second.empty()) calls = v;
  }
  // Every crew-planning action calls [effCalls] at its end; (effectsCalled) starts at 0.
  EXPECT_DOUBLE_EQ(calls, static_cast<double>(crew.result.steps.size()));
}

}  // namespace
}  // namespace attache::symbolic
