// Memoization of module results: keyed by module, arguments and exactly the state values read
// through the callbacks — a hit never returns a result computed from different read values, a
// change elsewhere in the state still hits, whole-state readers and opted-out modules behave, and
// planning with and without the cache gives the same plan with fewer module calls.
#include <gtest/gtest.h>

#include <memory>

#include "planner/symbolic/module_cache.h"
#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/planner.h"
#include "tests/planner/symbolic/search_test_util.h"

namespace attache::symbolic {
namespace {

using test::find_atom;
using test::ground_text;

const char* kDomain = R"(
(define (domain memo)
  (:requirements :strips :typing :fluents :modules)
  (:types block)
  (:modules
    (levelCost ?b - block conditionchecker levelCost@libsearchTestModule.so)
    (clearAndLevel ?b - block conditionchecker clearAndLevel@libsearchTestModule.so)
    (countTrue conditionchecker countTrue@libsearchTestModule.so)
    (uncachedLevel ?b - block conditionchecker uncachedLevel@libsearchTestModule.so)
    (bumpLevel ?b - block (level ?b) effect bumpLevel@libsearchTestModule.so))
  (:predicates (clear ?b - block) (done ?b - block) (marked ?b - block))
  (:functions (level ?b - block))
  (:action mark :parameters (?b - block)
    :precondition (and (clear ?b) ([levelCost ?b]) ([clearAndLevel ?b]) ([countTrue])
                       ([uncachedLevel ?b]))
    :effect (marked ?b))
  (:action unclear :parameters (?b - block)
    :precondition (clear ?b)
    :effect (not (clear ?b)))
  (:action bump :parameters (?b - block)
    :precondition (marked ?b)
    :effect (and ([bumpLevel ?b]) (done ?b))))
)";

const char* kProblem = R"(
(define (problem p) (:domain memo)
  (:objects a b - block)
  (:init (clear a) (clear b) (= (level a) 2) (= (level b) 5))
  (:goal (and (done a) (done b))))
)";

struct Fixture {
  test::Grounded g = ground_text(kDomain, kProblem);
  std::unique_ptr<ModuleRuntime> runtime;
  std::unique_ptr<MemoizingModuleOracle> oracle;
  StateLayout layout{g.task};

  explicit Fixture(bool memoize = true) {
    runtime = std::make_unique<ModuleRuntime>(g.domain, g.problem,
                                              ModuleSearchPath{{ATTACHE_TEST_MODULE_DIR}});
    runtime->init();
    oracle = std::make_unique<MemoizingModuleOracle>(g.task, *runtime, memoize);
  }
  ModuleCallId call(const std::string& module, const std::string& object) const {
    const int m = g.domain.find_module(module);
    const int o = g.problem.find_object(object);
    for (ModuleCallId c = 0; c < static_cast<int>(g.task.module_calls.size()); ++c) {
      const GroundModuleCall& mc = g.task.module_calls[c];
      if (mc.module == m && (o < 0 ? mc.args.empty() : mc.args == std::vector<int>{o})) return c;
    }
    ADD_FAILURE() << "no ground call " << module << " " << object;
    return 0;
  }
  FluentId fluent(const std::string& object) const {
    for (FluentId f = 0; f < g.task.num_fluents(); ++f) {
      if (g.task.fluent_string(f) == "(level " + object + ")") return f;
    }
    ADD_FAILURE() << "no fluent (level " << object << ")";
    return 0;
  }
  const ModuleCallCounters& counters(const std::string& module) const {
    return oracle->counters(g.domain.find_module(module));
  }
};

TEST(ModuleCache, HitsOnlyWhenTheReadValuesMatch) {
  Fixture f;
  StateBuffer s = make_initial_state(f.g.task, &f.layout);
  const ModuleCallId la = f.call("levelcost", "a");
  EXPECT_DOUBLE_EQ(f.oracle->evaluate(la, s.view(), 0), 2.0);
  EXPECT_DOUBLE_EQ(f.oracle->evaluate(la, s.view(), 0), 2.0);
  EXPECT_EQ(f.counters("levelcost").calls, 1);
  EXPECT_EQ(f.counters("levelcost").cache_hits, 1);
  // A value the module did not read changed: still a hit.
  s.set_value(f.fluent("b"), 9);
  s.clear_atom(find_atom(f.g.task, "(clear a)"));
  EXPECT_DOUBLE_EQ(f.oracle->evaluate(la, s.view(), 0), 2.0);
  EXPECT_EQ(f.counters("levelcost").calls, 1);
  // The value it read changed: a miss with the new answer, then both are cached.
  s.set_value(f.fluent("a"), -1);
  EXPECT_EQ(f.oracle->evaluate(la, s.view(), 0), kInfinity);
  s.set_value(f.fluent("a"), 2);
  EXPECT_DOUBLE_EQ(f.oracle->evaluate(la, s.view(), 0), 2.0);
  EXPECT_EQ(f.counters("levelcost").calls, 2);
  EXPECT_EQ(f.counters("levelcost").lookups, 5);
  // Other arguments are other keys.
  EXPECT_DOUBLE_EQ(f.oracle->evaluate(f.call("levelcost", "b"), s.view(), 0), 9.0);
  EXPECT_EQ(f.counters("levelcost").calls, 3);
}

TEST(ModuleCache, ReadSetsThatDependOnEarlierValues) {
  Fixture f;
  StateBuffer s = make_initial_state(f.g.task, &f.layout);
  const ModuleCallId c = f.call("clearandlevel", "a");
  const AtomId clear_a = find_atom(f.g.task, "(clear a)");
  EXPECT_DOUBLE_EQ(f.oracle->evaluate(c, s.view(), 0), 2.0);  // reads clear, then level
  s.clear_atom(clear_a);
  EXPECT_EQ(f.oracle->evaluate(c, s.view(), 0), kInfinity);  // reads clear only
  s.set_value(f.fluent("a"), 7);
  EXPECT_EQ(f.oracle->evaluate(c, s.view(), 0), kInfinity);  // hit: level was not read
  EXPECT_EQ(f.counters("clearandlevel").calls, 2);
  s.set_atom(clear_a);
  EXPECT_DOUBLE_EQ(f.oracle->evaluate(c, s.view(), 0), 7.0);  // miss: level 7 never seen
  s.set_value(f.fluent("a"), 2);
  EXPECT_DOUBLE_EQ(f.oracle->evaluate(c, s.view(), 0), 2.0);  // hit
  EXPECT_EQ(f.counters("clearandlevel").calls, 3);
  EXPECT_EQ(f.counters("clearandlevel").cache_hits, 2);
}

TEST(ModuleCache, WholeStateReadersAreKeyedByTheWholeState) {
  Fixture f;
  StateBuffer s = make_initial_state(f.g.task, &f.layout);
  const ModuleCallId c = f.call("counttrue", "");
  EXPECT_DOUBLE_EQ(f.oracle->evaluate(c, s.view(), 0), 2.0);  // (clear a) (clear b)
  EXPECT_DOUBLE_EQ(f.oracle->evaluate(c, s.view(), 0), 2.0);
  EXPECT_EQ(f.counters("counttrue").calls, 1);
  s.set_atom(find_atom(f.g.task, "(marked a)"));
  EXPECT_DOUBLE_EQ(f.oracle->evaluate(c, s.view(), 0), 3.0);
  EXPECT_EQ(f.counters("counttrue").calls, 2);
}

TEST(ModuleCache, OptedOutModulesAndDisabledCacheCallEveryTime) {
  Fixture f;
  const StateBuffer s = make_initial_state(f.g.task, &f.layout);
  const ModuleCallId c = f.call("uncachedlevel", "a");
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(f.oracle->evaluate(c, s.view(), 0), 2.0);
  EXPECT_EQ(f.counters("uncachedlevel").calls, 3);
  EXPECT_EQ(f.counters("uncachedlevel").cache_hits, 0);

  Fixture off(false);
  const StateBuffer s2 = make_initial_state(off.g.task, &off.layout);
  for (int i = 0; i < 3; ++i) off.oracle->evaluate(off.call("levelcost", "a"), s2.view(), 0);
  EXPECT_EQ(off.counters("levelcost").calls, 3);
}

TEST(ModuleCache, EffectModulesAreKeyedByTheWrittenValues) {
  Fixture f;
  StateBuffer s = make_initial_state(f.g.task, &f.layout);
  const ModuleCallId c = f.call("bumplevel", "a");
  std::vector<double> w{s.value(f.fluent("a"))};
  EXPECT_TRUE(f.oracle->apply_effect(c, s.view(), w));
  EXPECT_DOUBLE_EQ(w[0], 3.0);
  w = {s.value(f.fluent("a"))};
  EXPECT_TRUE(f.oracle->apply_effect(c, s.view(), w));
  EXPECT_DOUBLE_EQ(w[0], 3.0);
  EXPECT_EQ(f.counters("bumplevel").cache_hits, 1);
  s.set_value(f.fluent("a"), 10);
  w = {10};
  EXPECT_TRUE(f.oracle->apply_effect(c, s.view(), w));
  EXPECT_DOUBLE_EQ(w[0], 11.0);
  EXPECT_EQ(f.counters("bumplevel").calls, 2);
}

TEST(ModuleCache, PlanningWithAndWithoutTheCacheAgrees) {
  const auto g = ground_text(kDomain, kProblem);
  PlannerOptions on;
  on.module_path.dirs = {ATTACHE_TEST_MODULE_DIR};
  PlannerOptions off = on;
  off.memoize_modules = false;
  const PlanResult a = plan(g.domain, g.problem, on);
  const PlanResult b = plan(g.domain, g.problem, off);
  ASSERT_EQ(a.status, SearchStatus::Solved);
  ASSERT_EQ(b.status, SearchStatus::Solved);
  EXPECT_EQ(format_ipc_plan(a), format_ipc_plan(b));
  long calls_on = 0, calls_off = 0, hits = 0;
  for (const ModuleReport& m : a.modules) {
    calls_on += m.calls;
    hits += m.cache_hits;
    EXPECT_EQ(m.lookups, m.calls + m.cache_hits) << m.name;
  }
  for (const ModuleReport& m : b.modules) calls_off += m.calls;
  EXPECT_GT(hits, 0);
  EXPECT_LT(calls_on, calls_off);
}

}  // namespace
}  // namespace attache::symbolic
