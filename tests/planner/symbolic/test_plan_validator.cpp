// The independent plan validator on hand-written plans: semantics of every construct it replays
// (ADL, numeric fluents, durative sequential semantics, modules), the first failing step and its
// reason, and IPC/TFD-M benchmark instances from ../shared (skipped when absent).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/plan_reader.h"
#include "planner/symbolic/plan_validator.h"
#include "planner/symbolic/planner.h"
#include "tests/planner/symbolic/pddl_test_util.h"

namespace attache::symbolic {
namespace {

using test::location_of;

/// Domain + problem + (optional) modules + validator, from text.
struct Task {
  std::vector<Warning> warnings;
  Domain domain;
  Problem problem;
  std::unique_ptr<ModuleRuntime> modules;

  Task(const std::string& domain_text, const std::string& problem_text,
       const std::string& domain_file = "d.pddl") {
    domain = parse_domain(domain_text, domain_file, warnings);
    problem = parse_problem(problem_text, "p.pddl", domain, warnings);
    if (!domain.modules.empty() || !problem.module_options.empty()) {
      modules = std::make_unique<ModuleRuntime>(domain, problem,
                                                ModuleSearchPath{{ATTACHE_TEST_MODULE_DIR}, false});
      modules->init();
    }
  }
  static Task files(const std::string& domain_path, const std::string& problem_path) {
    return Task(read_text_file(domain_path), read_text_file(problem_path), domain_path);
  }
  ValidationResult validate(const std::string& plan_text) {
    const Plan plan = read_plan(plan_text, "plan.txt", domain, problem);
    return PlanValidator(domain, problem, modules.get()).validate(plan);
  }
  double value(const ValidationResult& r, const std::string& fn,
               const std::vector<std::string>& args) const {
    std::vector<int> objs;
    for (const std::string& a : args) objs.push_back(problem.find_object(a));
    return r.final_state.value(domain.find_function(fn), objs);
  }
};

// ---- classical ADL + numeric ----------------------------------------------------------------

const char* const kAdlDomain = R"((define (domain adl)
  (:requirements :adl :typing :numeric-fluents)
  (:types truck place package)
  (:constants depot - place)
  (:predicates (at ?t - truck ?p - place) (road ?a ?b - place) (in ?k - package ?t - truck)
               (delivered ?k - package) (pkg-at ?k - package ?p - place))
  (:functions (fuel ?t - truck) (cost))
  (:action drive :parameters (?t - truck ?a ?b - place)
    :precondition (and (at ?t ?a) (or (road ?a ?b) (road ?b ?a)) (>= (fuel ?t) 1)
                       (not (= ?a ?b)))
    :effect (and (not (at ?t ?a)) (at ?t ?b) (decrease (fuel ?t) 1) (increase (cost) 2)))
  (:action unload-all :parameters (?t - truck ?p - place)
    :precondition (and (at ?t ?p) (exists (?k - package) (in ?k ?t)))
    :effect (forall (?k - package)
              (when (in ?k ?t) (and (not (in ?k ?t)) (pkg-at ?k ?p) (delivered ?k)))))
  (:action refuel :parameters (?t - truck)
    :precondition (imply (at ?t depot) (< (fuel ?t) 1))
    :effect (assign (fuel ?t) (* 2 (+ 1 1)))))
)";

const char* const kAdlProblem = R"((define (problem p) (:domain adl)
  (:objects t1 - truck a b - place k1 k2 k3 - package)
  (:init (at t1 depot) (road depot a) (road b a) (in k1 t1) (in k2 t1) (= (fuel t1) 2) (= (cost) 0))
  (:goal (and (delivered k1) (delivered k2) (forall (?k - package) (not (in ?k t1)))))
  (:metric minimize (cost))))";

TEST(PlanValidator, ClassicalAdlNumericPlanIsValid) {
  Task t(kAdlDomain, kAdlProblem);
  const ValidationResult r = t.validate("(drive t1 depot a)\n(drive t1 a b)\n(unload-all t1 b)\n");
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_EQ(r.steps_applied, 3u);
  EXPECT_DOUBLE_EQ(r.makespan, 3.0);  // plain actions without [d] take one time unit
  EXPECT_TRUE(r.has_metric);
  EXPECT_EQ(r.metric, 4.0);
  EXPECT_EQ(t.value(r, "fuel", {"t1"}), 0.0);
  const int k1 = t.problem.find_object("k1");
  const int b = t.problem.find_object("b");
  EXPECT_TRUE(r.final_state.holds(t.domain.find_predicate("pkg-at"), {k1, b}));
  // k3 was never in the truck: the conditional effect must not fire for it.
  EXPECT_FALSE(
      r.final_state.holds(t.domain.find_predicate("delivered"), {t.problem.find_object("k3")}));
}

TEST(PlanValidator, ReportsTheFirstFailingStepAndWhy) {
  Task t(kAdlDomain, kAdlProblem);
  const std::string plan =
      "(drive t1 depot a)\n(drive t1 a b)\n(drive t1 b a)\n(unload-all t1 a)\n";
  const ValidationResult r = t.validate(plan);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 2);
  EXPECT_EQ(r.step_where.str(), location_of("plan.txt", plan, "(drive t1 b a)"));
  EXPECT_EQ(r.reason, "precondition: numeric condition (>= 0 1) is false");
  EXPECT_EQ(r.culprit_where.str(), location_of("d.pddl", kAdlDomain, "(>= (fuel ?t) 1)"));
  EXPECT_EQ(r.steps_applied, 2u);
}

TEST(PlanValidator, ExplainsAtomsNegationsAndDisjunctions) {
  Task t(kAdlDomain, kAdlProblem);
  EXPECT_EQ(t.validate("(drive t1 a b)\n").reason, "precondition: (at t1 a) is false");
  EXPECT_EQ(t.validate("(drive t1 depot depot)\n").reason,
            "precondition: none of the alternatives of (or ...) holds");
  EXPECT_EQ(t.validate("(unload-all t1 depot)\n(unload-all t1 depot)\n").reason,
            "precondition: no binding of the (exists ...) variables makes it true");
  // imply: at the depot with fuel 2 the consequent (< (fuel t1) 1) fails.
  EXPECT_EQ(t.validate("(refuel t1)\n").reason, "precondition: numeric condition (< 2 1) is false");
  const ValidationResult refuel = t.validate("(drive t1 depot a)\n(refuel t1)\n");
  EXPECT_EQ(t.value(refuel, "fuel", {"t1"}), 4.0);
}

TEST(PlanValidator, GoalFailureNamesTheMissingFact) {
  Task t(kAdlDomain, kAdlProblem);
  const ValidationResult r = t.validate("(drive t1 depot a)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, -1);
  EXPECT_EQ(r.reason, "the goal is not reached: (delivered k1) is false");
  EXPECT_EQ(r.steps_applied, 1u);
}

TEST(PlanValidator, ArgumentTypesAreChecked) {
  Task t(kAdlDomain, kAdlProblem);
  const ValidationResult r = t.validate("(drive t1 depot k1)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 0);
  EXPECT_EQ(r.reason, "argument 3 (?b) must be of type place, but 'k1' is not");
}

// ---- durative, sequential semantics -----------------------------------------------------------

const char* const kDurativeDomain = R"((define (domain dur)
  (:requirements :typing :durative-actions :numeric-fluents)
  (:types arm box)
  (:predicates (moving ?a - arm) (free ?a - arm) (holding ?a - arm ?b - box) (on-table ?b - box)
               (fragile ?b - box))
  (:functions (dist ?b - box) (energy))
  (:durative-action pick :parameters (?a - arm ?b - box)
    :duration (= ?duration (* 2 (dist ?b)))
    :condition (and (at start (free ?a)) (at start (on-table ?b)) (over all (moving ?a))
                    (at end (>= (energy) ?duration)))
    :effect (and (at start (moving ?a)) (at start (not (free ?a)))
                 (at end (not (moving ?a))) (at end (holding ?a ?b)) (at end (not (on-table ?b)))
                 (at end (decrease (energy) ?duration))
                 (when (at start (fragile ?b)) (at end (increase (energy) 100)))))
  (:durative-action drop :parameters (?a - arm ?b - box)
    :duration (and (>= ?duration 1) (<= ?duration 3))
    :condition (and (at start (holding ?a ?b)) (over all (not (free ?a))))
    :effect (and (at start (free ?a)) (at end (not (holding ?a ?b))) (at end (on-table ?b)))))
)";

const char* const kDurativeProblem = R"((define (problem p) (:domain dur)
  (:objects r - arm b1 b2 - box)
  (:init (free r) (on-table b1) (on-table b2) (fragile b2) (= (dist b1) 1.5) (= (dist b2) 2)
         (= (energy) 10))
  (:goal (and (holding r b1)))
  (:metric minimize (total-time))))";

TEST(PlanValidator, DurativePlanWithDurationsFromExpressions) {
  Task t(kDurativeDomain, kDurativeProblem);
  const ValidationResult r = t.validate("0.000: (pick r b1) [3.000]\n");
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.makespan, 3.0);
  EXPECT_DOUBLE_EQ(r.metric, 3.0);
  EXPECT_DOUBLE_EQ(t.value(r, "energy", {}), 7.0);
  // Steps without times run back to back with the domain's durations.
  const ValidationResult untimed = t.validate("(pick r b2)\n");
  EXPECT_DOUBLE_EQ(untimed.makespan, 4.0);
  // (when (at start (fragile b2)) (at end ...)): the at-start-timed condition fires.
  EXPECT_DOUBLE_EQ(t.value(untimed, "energy", {}), 10.0 - 4.0 + 100.0);
}

TEST(PlanValidator, DurationMismatchAndBounds) {
  Task t(kDurativeDomain, kDurativeProblem);
  EXPECT_EQ(t.validate("0: (pick r b1) [2]\n").reason,
            "duration 2.000 in the plan, but the action's :duration gives 3.000");
  EXPECT_TRUE(t.validate("0: (pick r b1) [3.0004]\n").valid);  // printed with 3 decimals
  EXPECT_EQ(t.validate("0: (pick r b1) [3]\n3: (drop r b1) [4]\n").reason,
            "duration 4.000 violates the action's :duration bounds [1.000, 3.000]");
}

TEST(PlanValidator, OverlappingStepsViolateSequentialSemantics) {
  Task t(kDurativeDomain, kDurativeProblem);
  const ValidationResult r = t.validate("0: (pick r b1) [3]\n2: (drop r b1) [1]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 1);
  EXPECT_EQ(r.reason,
            "starts at 2.000 but the previous step ends at 3.000: plans have sequential "
            "semantics (no two actions overlap)");
  EXPECT_EQ(
      t.validate("5: (pick r b1) [3]\n1: (drop r b1) [1]\n").reason,
      "starts at 1.000, before the previous step (5.000); steps must be listed in time order");
}

TEST(PlanValidator, OverAllAndAtEndConditionsHoldAfterTheStartEffects) {
  Task t(kDurativeDomain, kDurativeProblem);
  // drop's at-start effect frees the arm, which its over-all condition forbids.
  const ValidationResult r = t.validate("0: (pick r b1) [3]\n3: (drop r b1) [1]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 1);
  EXPECT_EQ(r.reason, "over-all condition: (free r) is true but must be false");
  // pick b2 takes 4 energy units... twice b2 is not on the table any more.
  Task low(kDurativeDomain, std::string(kDurativeProblem)
                                .replace(std::string(kDurativeProblem).find("(= (energy) 10)"), 15,
                                         "(= (energy) 3)"));
  EXPECT_EQ(low.validate("0: (pick r b2) [4]\n").reason,
            "at-end condition: numeric condition (>= 3 4) is false");
}

// ---- modules ----------------------------------------------------------------------------------

const char* const kModuleDomain = R"((define (domain m)
  (:requirements :typing :durative-actions :numeric-fluents :modules)
  (:types location)
  (:modules (checkTrue ?l - location conditionchecker checkTrue@libtestModule.so)
            (count ?l - location (stepped-on ?l) effect countIt@libtestModule.so)
            (costDrive ?a ?b - location cost costDrive@libtestModule.so)
            (boom ?l - location conditionchecker throwingChecker@libfaultyModule.so)
            (boomEffect ?l - location (stepped-on ?l) effect throwingEffect@libfaultyModule.so))
  (:predicates (at ?l - location) (safe ?l - location))
  (:functions (stepped-on ?l - location))
  (:durative-action drive :parameters (?a ?b - location)
    :duration (= ?duration [costDrive ?a ?b])
    :condition (and (at start (at ?a)) (at start ([checkTrue ?b])))
    :effect (and (at start (not (at ?a))) (at end (at ?b)) (at end ([count ?b]))))
  (:durative-action risky :parameters (?a ?b - location)
    :duration (= ?duration 1)
    :condition (and (at start (at ?a)) (at start (or (safe ?b) ([boom ?b]))))
    :effect (and (at start (not (at ?a))) (at end (at ?b)) (at end ([boomEffect ?b])))))
)";
const char* const kModuleProblem = R"((define (problem p) (:domain m)
  (:objects l1 l2 l3 - location) (:init (at l1) (safe l2)) (:goal (at l3))))";

TEST(PlanValidator, CostConditionAndEffectModules) {
  Task t(kModuleDomain, kModuleProblem);
  const ValidationResult r =
      t.validate("0.000: (drive l1 l2) [10.000]\n10.000: (drive l2 l3) [10.000]\n");
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.makespan, 20.0);
  // countIt read the uninitialised (stepped-on l3) as 0 and wrote 1.
  EXPECT_DOUBLE_EQ(t.value(r, "stepped-on", {"l3"}), 1.0);
  EXPECT_DOUBLE_EQ(t.value(r, "stepped-on", {"l2"}), 1.0);
  EXPECT_EQ(t.validate("0: (drive l1 l3) [20]\n").reason,
            "duration 20.000 in the plan, but the action's :duration gives 42.000");
  EXPECT_GE(t.modules->stats(t.domain.find_module("costdrive")).calls, 3);
}

TEST(PlanValidator, ThrowingModulesAreFalseOrNoEffectWithAWarning) {
  Task t(kModuleDomain, kModuleProblem);
  // (safe l2) short-circuits the or: the throwing checker is not consulted, but the throwing
  // effect is: it is ignored with a warning and the plan still reaches l2... not the goal.
  const ValidationResult ok = t.validate("0: (risky l1 l2) [1]\n");
  EXPECT_EQ(ok.reason, "the goal is not reached: (at l3) is false");
  ASSERT_EQ(ok.warnings.size(), 1u);
  EXPECT_NE(ok.warnings[0].find("module 'boomeffect' (throwingEffect@libfaultyModule.so) threw a "
                                "non-standard exception on [boomeffect l2]"),
            std::string::npos)
      << ok.warnings[0];
  const ValidationResult r = t.validate("0: (risky l1 l3) [1]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 0);
  EXPECT_EQ(r.reason, "at-start condition: none of the alternatives of (or ...) holds");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("module 'boom' (throwingChecker@libfaultyModule.so) threw "
                               "std::runtime_error: geometry backend exploded on [boom l3]"),
            std::string::npos)
      << r.warnings[0];
}

TEST(PlanValidator, AModuleConditionThatFailsIsTheReason) {
  const std::string domain =
      std::string(kModuleDomain)
          .replace(std::string(kModuleDomain).find("(or (safe ?b) ([boom ?b]))"), 26,
                   "([boom ?b])");
  Task t(domain, kModuleProblem);
  const ValidationResult r = t.validate("0: (risky l1 l2) [1]\n");
  EXPECT_EQ(r.reason.rfind("at-start condition: [boom l2] failed: module 'boom' "
                           "(throwingChecker@libfaultyModule.so) threw std::runtime_error",
                           0),
            0u)
      << r.reason;
  EXPECT_EQ(r.culprit_where.str(), location_of("d.pddl", domain, "[boom ?b]"));
}

// ---- benchmark instances (../shared) ------------------------------------------------------------

TEST(PlanValidatorBenchmarks, IpcBlocksHandWrittenPlans) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  Task t = Task::files(dir + "/ipc/blocks/domain.pddl", dir + "/ipc/blocks/probBLOCKS-4-0.pddl");
  const char* const plan =
      "(pick-up b)\n(stack b a)\n(pick-up c)\n(stack c b)\n(pick-up d)\n(stack d c)\n";
  EXPECT_TRUE(t.validate(plan).valid);
  const ValidationResult swapped =
      t.validate("(pick-up b)\n(pick-up c)\n(stack b a)\n(stack c b)\n(pick-up d)\n(stack d c)\n");
  EXPECT_FALSE(swapped.valid);
  EXPECT_EQ(swapped.failed_step, 1);
  EXPECT_EQ(swapped.reason, "precondition: (handempty) is false");
  EXPECT_EQ(t.validate("(pick-up b)\n(stack b a)\n(pick-up c)\n(stack c b)\n").reason,
            "the goal is not reached: (on d c) is false");
}

TEST(PlanValidatorBenchmarks, TfdModularPegSolitaireAndCosttest) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  Task peg = Task::files(dir + "/tfd-modular/modules-test/domain-modules.pddl",
                         dir + "/tfd-modular/modules-test/p00.pddl");
  const ValidationResult r = peg.validate(
      "0.000: (jump pos-1 pos-2 pos-3) [1.000]\n1.000: (jump pos-3 pos-4 pos-5) [1.000]\n");
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.metric, 2.0);
  EXPECT_DOUBLE_EQ(peg.value(r, "stepped-on", {"pos-3"}), 1.0);
  EXPECT_DOUBLE_EQ(peg.value(r, "stepped-on", {"pos-5"}), 1.0);
  EXPECT_EQ(peg.validate("0: (jump pos-2 pos-3 pos-4) [1]\n").reason,
            "at-start condition: (occupied pos-3) is false");

  Task cost = Task::files(dir + "/tfd-modular/costtest/domain_cost.pddl",
                          dir + "/tfd-modular/costtest/p01.pddl");
  const ValidationResult direct = cost.validate("0: (drive l1 l3 car1) [42]\n");
  EXPECT_TRUE(direct.valid) << direct.reason;
  EXPECT_DOUBLE_EQ(direct.makespan, 42.0);
  const ValidationResult via =
      cost.validate("0: (drive l1 l2 car1) [10]\n10: (drive l2 l3 car1) [10]\n");
  EXPECT_TRUE(via.valid) << via.reason;
  EXPECT_DOUBLE_EQ(via.makespan, 20.0);
  EXPECT_EQ(cost.validate("0: (drive l1 l1 car1) [1]\n").reason,
            "at-start condition: (= l1 l1) is true but must be false");
}

TEST(PlanValidatorBenchmarks, TfdModularCrewPlanningHandWrittenPlan) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  Task crew = Task::files(dir + "/tfd-modular/crewplanning-modules/domain-modules.pddl",
                          dir + "/tfd-modular/crewplanning-modules/p01.pddl");
  const std::string day =
      "(post_sleep c1 d0 d1)\n(initialize_day d1 d2)\n(have_meal c1 d1)\n(exercise c1 d1 e1)\n"
      "(change_filter spaceshipFilter c1 d1)\n(remove_sleep_station rpcm1 c1)\n"
      "(first_reconfigurate_thermal_loops rpcm1 c1)\n(replace_rpcm rpcm1 c1)\n"
      "(assemble_sleep_station rpcm1 c1)\n(second_reconfigurate_thermal_loops rpcm1 c1)\n"
      "(finish_rpcm rpcm1 c1 d1)\n";
  const ValidationResult r = crew.validate(day + "(sleep c1 d1)\n");
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.makespan, 195 + 1440 + 60 * 3 + 60 * 4 + 180 + 1 + 600);
  EXPECT_DOUBLE_EQ(crew.value(r, "effectscalled", {}), 12.0);  // [effCalls] at every step's end
  // Sleeping first leaves c1 unavailable: the module condition is the first to fail.
  const ValidationResult early = crew.validate(
      "(post_sleep c1 d0 d1)\n(have_meal c1 d1)\n(exercise c1 d1 e1)\n(sleep c1 d1)\n"
      "(change_filter spaceshipFilter c1 d1)\n");
  EXPECT_EQ(early.failed_step, 4);
  EXPECT_EQ(early.reason.rfind("at-start condition: [availablemod c1] does not hold", 0), 0u)
      << early.reason;
}

/// The planner's plans for the first small instance of every IPC domain (by REFERENCE.md
/// order), checked by this validator rather than the search's own replay.
TEST(PlanValidatorBenchmarks, PlannerPlansForIpcDomainsAreValid) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  constexpr long kMaxReferenceExpansions = 500;
  std::ifstream in(dir + "/ipc/REFERENCE.md");
  std::set<std::string> done;
  std::string line;
  int validated = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '|')) {
      const auto b = cell.find_first_not_of(' ');
      const auto e = cell.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    // "| domain | problem | length | expanded | ..." splits into "", domain, problem, ...
    if (cells.size() < 5 || cells[2].find(".pddl") == std::string::npos) continue;
    char* end = nullptr;
    const long expanded = std::strtol(cells[4].c_str(), &end, 10);
    if (end == cells[4].c_str() || expanded > kMaxReferenceExpansions) continue;
    if (!done.insert(cells[1]).second) continue;
    const std::string folder = dir + "/ipc/" + cells[1] + "/";
    const std::string domain_file = folder + "domain.pddl";
    SCOPED_TRACE(cells[1] + "/" + cells[2]);
    Task t = Task::files(domain_file, folder + cells[2]);
    PlannerOptions options;
    options.limits.time_limit_seconds = 20;
    const PlanResult result = plan(t.domain, t.problem, options);
    ASSERT_EQ(result.status, SearchStatus::Solved);
    const ValidationResult r = t.validate(format_ipc_plan(result));
    EXPECT_TRUE(r.valid) << r.reason;
    EXPECT_EQ(r.steps_applied, result.steps.size());
    ++validated;
  }
  EXPECT_GE(validated, 10);
}

}  // namespace
}  // namespace attache::symbolic
