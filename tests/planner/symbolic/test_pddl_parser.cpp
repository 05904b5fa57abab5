#include <gtest/gtest.h>

#include "planner/symbolic/pddl_parser.h"
#include "tests/planner/symbolic/pddl_test_util.h"

namespace attache::symbolic {
namespace {

using test::location_of;

// The manipulation domain of the paper's section II, with its pick-up excerpt completed.
const char* const kManipulationHead = R"((define (domain manipulation)
  (:requirements :typing :durative-actions :numeric-fluents :modules)
  (:types movable static grasp - object)
  (:predicates (arm_moving) (on ?x - movable ?y - static) (handempty) (holding ?x - movable ?g - grasp))
  (:functions (q0) (q1) (q2) (q3) (q4) (q5) (q6)
              (p0 ?o - movable) (p1 ?o - movable) (p2 ?o - movable) (p3 ?o - movable)
              (p4 ?o - movable) (p5 ?o - movable) (p6 ?o - movable) (p7 ?o - movable)
              (p8 ?o - movable) (p9 ?o - movable) (p10 ?o - movable) (p11 ?o - movable))
  (:modules
   (checkTransit ?target - movable
     ?place - static ?grasp - grasp
     conditionchecker checkTransit@libTraj.so)
   (applyTransit ?target - movable
     ?place - static ?grasp - grasp
     (q0) (q1) (q2) (q3) (q4) (q5) (q6)
     (p0 ?target) (p1 ?target) (p2 ?target)
     (p3 ?target) (p4 ?target) (p5 ?target)
     (p6 ?target) (p7 ?target) (p8 ?target)
     (p9 ?target) (p10 ?target) (p11 ?target)
     effect applyTransit@libTraj.so))
)";

std::string pick_up(const char* grasp_param) {
  return std::string(R"(  (:durative-action pick-up
   :parameters (?x - movable
     ?y - static )") +
         grasp_param + R"( - grasp)
   :duration (= ?duration 1)
   :condition (and
      (at start (not (arm_moving)))
      (at start (on ?x ?y))
      (at start (handempty))
      (at start ([checkTransit ?x ?y ?g])))
   :effect
     (and
       (at start (arm_moving))
       (at end (not(arm_moving)))
       (at end (not (on ?x ?y)))
       (at end (not (handempty)))
       (at end (holding ?x ?g))
       (at end ([applyTransit ?x ?y ?g]))))
)
)";
}

Domain parse(const std::string& text, std::vector<Warning>* warnings = nullptr) {
  std::vector<Warning> w;
  Domain d = parse_domain(text, "d.pddl", w);
  if (warnings) *warnings = w;
  return d;
}

/// Expects parsing `text` as a domain to fail with exactly `message` at `where`.
void expect_domain_error(const std::string& text, const std::string& where,
                         const std::string& message) {
  std::vector<Warning> w;
  try {
    parse_domain(text, "d.pddl", w);
    ADD_FAILURE() << "expected: " << where << ": error: " << message;
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), where + ": error: " + message);
    EXPECT_EQ(e.code(), ExitCode::DataError);
  }
}

TEST(PddlParser, PaperPickUpExcerptUsesUndeclaredGrasp) {
  // The paper declares `?q - grasp` but uses `?g`: the first use must be reported.
  const std::string text = std::string(kManipulationHead) + pick_up("?q");
  expect_domain_error(text, location_of("d.pddl", text, "?g]"),
                      "undefined variable ?g (in scope: ?x, ?y, ?q)");
}

TEST(PddlParser, PaperPickUpWithFixedParameterParses) {
  const Domain d = parse(std::string(kManipulationHead) + pick_up("?g"));
  ASSERT_EQ(d.modules.size(), 2u);
  const ModuleDecl& check = d.modules[0];
  EXPECT_EQ(check.name, "checktransit");
  EXPECT_EQ(check.function, "checkTransit");  // case preserved
  EXPECT_EQ(check.library, "libTraj.so");
  EXPECT_EQ(check.kind, ModuleKind::ConditionChecker);
  ASSERT_EQ(check.params.size(), 3u);
  EXPECT_EQ(check.params[2].name, "?grasp");
  EXPECT_EQ(d.types[check.params[2].types[0]].name, "grasp");
  const ModuleDecl& apply = d.modules[1];
  EXPECT_EQ(apply.kind, ModuleKind::Effect);
  ASSERT_EQ(apply.written.size(), 19u);
  EXPECT_EQ(d.functions[apply.written[7].function].name, "p0");
  ASSERT_EQ(apply.written[7].args.size(), 1u);
  EXPECT_EQ(apply.written[7].args[0].kind, Term::Kind::Variable);
  EXPECT_EQ(apply.written[7].args[0].slot, 0);

  ASSERT_EQ(d.actions.size(), 1u);
  const Action& a = d.actions[0];
  EXPECT_TRUE(a.durative);
  EXPECT_EQ(a.num_slots, 3);
  ASSERT_EQ(a.duration.size(), 1u);
  EXPECT_EQ(a.duration[0].value.kind, NumericExpr::Kind::Number);
  EXPECT_EQ(a.duration[0].value.value, 1.0);
  ASSERT_EQ(a.conditions.size(), 1u);
  EXPECT_EQ(a.conditions[0].when, TimeSpec::AtStart);
  const Condition& c = a.conditions[0].condition;
  ASSERT_EQ(c.kind, Condition::Kind::And);
  ASSERT_EQ(c.children.size(), 4u);
  EXPECT_EQ(c.children[0].kind, Condition::Kind::Not);
  const Condition& m = c.children[3];
  ASSERT_EQ(m.kind, Condition::Kind::Module);
  EXPECT_EQ(m.module.module, 0);
  ASSERT_EQ(m.module.args.size(), 3u);
  EXPECT_EQ(m.module.args[2].slot, 2);
  ASSERT_EQ(a.effects.size(), 2u);
  EXPECT_EQ(a.effects[0].when, TimeSpec::AtStart);
  EXPECT_EQ(a.effects[0].effect.kind, Effect::Kind::Add);
  EXPECT_EQ(a.effects[1].when, TimeSpec::AtEnd);
  ASSERT_EQ(a.effects[1].effect.children.size(), 5u);
  EXPECT_EQ(a.effects[1].effect.children[0].kind, Effect::Kind::Delete);
  EXPECT_EQ(a.effects[1].effect.children[4].kind, Effect::Kind::Module);
  EXPECT_EQ(a.effects[1].effect.children[4].module.module, 1);
}

const char* const kBlocks = R"(; blocks with a twist
(define (domain BLOCKS)
  (:requirements :strips :typing :equality :adl)
  (:types block - object table)
  (:constants Floor - table)
  (:predicates (on ?x - block ?y - (either block table)) (clear ?x - (either block table))
               (holding ?x - block))
  (:functions (moves) - number)
  (:ACTION Move
    :Parameters (?b - block ?from ?to - (either block table))
    :precondition (and (on ?b ?from) (clear ?b) (clear ?to) (not (= ?from ?to))
                       (forall (?o - block) (not (holding ?o))))
    :effect (and (on ?b ?to) (not (on ?b ?from))
                 (forall (?o - block) (when (on ?o ?b) (clear ?o)))
                 (when (not (= ?from Floor)) (clear ?from))
                 (increase (moves) 1))))
)";

TEST(PddlParser, CaseInsensitiveAdlWithConstantsAndEither) {
  const Domain d = parse(kBlocks);
  EXPECT_EQ(d.name, "blocks");
  EXPECT_TRUE(d.requirements.count(":adl"));
  ASSERT_EQ(d.constants.size(), 1u);
  EXPECT_EQ(d.constants[0].name, "floor");
  const int block = d.find_type("block");
  const int table = d.find_type("table");
  ASSERT_GE(block, 0);
  ASSERT_GE(table, 0);
  EXPECT_EQ(d.predicates[0].params[1].types, (std::vector<int>{block, table}));
  ASSERT_EQ(d.actions.size(), 1u);
  const Action& a = d.actions[0];
  EXPECT_EQ(a.name, "move");
  EXPECT_FALSE(a.durative);
  EXPECT_EQ(a.num_slots, 5);  // 3 parameters + one ?o per quantifier
  const Condition& pre = a.conditions[0].condition;
  EXPECT_EQ(a.conditions[0].when, TimeSpec::None);
  ASSERT_EQ(pre.children.size(), 5u);
  EXPECT_EQ(pre.children[3].children[0].kind, Condition::Kind::Equals);
  EXPECT_EQ(pre.children[4].kind, Condition::Kind::Forall);
  EXPECT_EQ(pre.children[4].var_slots, (std::vector<int>{3}));
  const Effect& eff = a.effects[0].effect;
  ASSERT_EQ(eff.children.size(), 5u);
  const Effect& forall = eff.children[2];
  EXPECT_EQ(forall.kind, Effect::Kind::Forall);
  EXPECT_EQ(forall.var_slots, (std::vector<int>{4}));
  EXPECT_EQ(forall.children[0].kind, Effect::Kind::When);
  const Effect& when_floor = eff.children[3];
  const Term& floor = when_floor.condition.children[0].terms[1];
  EXPECT_EQ(floor.kind, Term::Kind::Object);
  EXPECT_EQ(floor.object, 0);
  EXPECT_EQ(eff.children[4].kind, Effect::Kind::Increase);
  EXPECT_TRUE(d.is_subtype(block, kObjectType));
  EXPECT_FALSE(d.is_subtype(block, table));
}

const char* const kProblem = R"((define (problem p1) (:domain blocks)
  (:objects a b - block t2 - table)
  (:init (on a Floor) (on b a) (clear b) (clear t2) (= (moves) 0))
  (:goal (and (on a b) (exists (?x - block) (clear ?x))))
  (:metric minimize (moves))
  (:moduleoptions (initTraj@libTraj.so -s Scene.dcscene))
  (:moduleexitoptions (dumpStats@libTraj.so Out.TXT)))
)";

TEST(PddlParser, ProblemWithModuleOptions) {
  const Domain d = parse(kBlocks);
  std::vector<Warning> w;
  const Problem p = parse_problem(kProblem, "p.pddl", d, w);
  EXPECT_TRUE(w.empty()) << w[0].str();
  ASSERT_EQ(p.objects.size(), 4u);  // the constant first
  EXPECT_EQ(p.objects[0].name, "floor");
  EXPECT_EQ(p.objects[3].name, "t2");
  ASSERT_EQ(p.init.size(), 4u);
  EXPECT_EQ(p.init[0].args[1].object, 0);
  ASSERT_EQ(p.init_values.size(), 1u);
  EXPECT_EQ(p.goal.kind, Condition::Kind::And);
  EXPECT_EQ(p.goal_num_slots, 1);
  EXPECT_EQ(p.metric.direction, Metric::Direction::Minimize);
  ASSERT_EQ(p.module_options.size(), 1u);
  EXPECT_EQ(p.module_options[0].function, "initTraj");
  EXPECT_EQ(p.module_options[0].library, "libTraj.so");
  EXPECT_EQ(p.module_options[0].args, (std::vector<std::string>{"-s", "Scene.dcscene"}));
  ASSERT_EQ(p.module_exit_options.size(), 1u);
  EXPECT_EQ(p.module_exit_options[0].args, (std::vector<std::string>{"Out.TXT"}));
}

// ---- negative cases: each names the location and what was expected -------------------------

struct DomainErrorCase {
  const char* name;
  const char* text;
  const char* needle;  ///< the reported location is this text's first occurrence
  const char* message;
};

class DomainErrors : public ::testing::TestWithParam<DomainErrorCase> {};

TEST_P(DomainErrors, ReportLocationAndExpectation) {
  const DomainErrorCase& c = GetParam();
  expect_domain_error(c.text, location_of("d.pddl", c.text, c.needle), c.message);
}

#define HEAD \
  "(define (domain d) (:types a b - object c - a)\n (:predicates (p ?x - a) (q ?x - b ?y - a))\n"

const DomainErrorCase kDomainErrors[] = {
    {"undefined_type", HEAD "(:action x :parameters (?v - truck) :effect (p ?v)))", "truck",
     "undefined type 'truck' (declare it in :types)"},
    {"undefined_predicate",
     HEAD "(:action x :parameters (?v - a) :precondition (r ?v) :effect ()))", "r ?v",
     "undefined predicate 'r'"},
    {"arity", HEAD "(:action x :parameters (?v - a) :effect (q ?v)))", "q ?v)",
     "predicate 'q' takes 2 arguments, got 1"},
    {"argument_type", HEAD "(:action x :parameters (?v - a ?w - b) :effect (q ?v ?w)))", "?v ?w))",
     "argument 1 of predicate 'q' must be a b, but ?v is an a"},
    {"subtype_is_fine_but_disjoint_is_not",
     HEAD "(:action x :parameters (?v - c ?w - b) :effect (and (p ?v) (p ?w))))", "?w))))",
     "argument 1 of predicate 'p' must be an a, but ?w is a b"},
    {"undefined_variable", HEAD "(:action x :parameters (?v - a) :effect (p ?u)))", "?u",
     "undefined variable ?u (in scope: ?v)"},
    {"undefined_constant", HEAD "(:action x :parameters () :effect (p k1)))", "k1",
     "undefined constant 'k1' (declare it in :constants)"},
    {"undefined_module", HEAD "(:action x :parameters (?v - a) :precondition ([m ?v]) :effect ()))",
     "m ?v", "undefined module 'm' (declare it in :modules)"},
    {"undefined_function", HEAD "(:action x :parameters () :effect (increase (fuel) 1)))", "fuel",
     "undefined function 'fuel' (declare it in :functions)"},
    {"effect_module_as_condition",
     HEAD "(:functions (f)) (:modules (m (f) effect fn@lib.so))\n"
          "(:action x :parameters () :precondition ([m]) :effect ()))",
     "m]",
     "module 'm' is declared as effect at d.pddl:3:28; a condition needs a conditionchecker or "
     "cost module"},
    {"module_arity",
     HEAD "(:modules (m ?x - a conditionchecker fn@lib.so))\n"
          "(:action x :parameters (?v - a) :precondition ([m ?v ?v]) :effect ()))",
     "m ?v ?v", "module 'm' takes 1 argument, got 2"},
    {"module_without_library", HEAD "(:modules (m ?x - a conditionchecker fnlib.so)))", "fnlib",
     "expected function@library (e.g. checkTransit@libTraj.so), found 'fnlib.so'"},
    {"module_bad_kind", HEAD "(:modules (m ?x - a grounding fn@lib.so)))", "grounding",
     "expected a module kind (conditionchecker, effect or cost), found 'grounding'"},
    {"predicate_used_as_function",
     HEAD "(:action x :parameters (?v - a) :precondition (> (p ?v) 1) :effect ()))", "p ?v) 1",
     "'p' is a predicate, not a numeric function"},
    {"duration_outside_durative",
     HEAD "(:functions (f)) (:action x :parameters () :effect (increase (f) ?duration)))",
     "?duration", "?duration is an object variable; expected a numeric expression"},
    {"time_specifier_in_plain_action",
     HEAD "(:action x :parameters (?v - a) :precondition (at start (p ?v)) :effect ()))",
     "(at start",
     "time specifier 'at start' is only allowed at the top of a durative action's "
     ":condition or :effect"},
    {"untimed_durative_condition",
     HEAD "(:durative-action x :parameters (?v - a) :duration (= ?duration 1)\n"
          " :condition (and (p ?v)) :effect ()))",
     "(p ?v))",
     "expected a timed condition (at start ...), (over all ...) or (at end ...), found (p ?v)"},
    {"missing_duration", HEAD "(:durative-action x :parameters (?v - a) :effect ()))",
     "(:durative-action", "durative action 'x' has no :duration"},
    {"duplicate_predicate", HEAD "(:predicates (p)))", "(:predicates (p))",
     "duplicate :predicates section (first at d.pddl:2:2)"},
    {"unknown_section", HEAD "(:axioms))", ":axioms",
     "unknown domain section ':axioms' (expected :requirements, :types, :constants, :predicates, "
     ":functions, :modules, :action or :durative-action)"},
    {"type_cycle", "(define (domain d) (:types a - b b - a))", "b - a",
     "type 'b' is its own supertype (cycle through 'a')"},
    {"problem_given_as_domain", "(define (problem p) (:domain d))", "(problem",
     "this is a problem file; expected a domain (define (domain name) ...)"},
    {"continuous_effect",
     HEAD "(:functions (f)) (:durative-action x :parameters () :duration (= ?duration 1)\n"
          " :condition () :effect (at end (increase (f) (* #t 2)))))",
     "#t", "continuous effects (#t) are not supported"},
    {"bad_action_key", HEAD "(:action x :parameters () :pre (p) :effect ()))", ":pre (p)",
     "unexpected ':pre' in :action 'x' (expected :parameters, :precondition or :effect)"},
};

INSTANTIATE_TEST_SUITE_P(Negative, DomainErrors, ::testing::ValuesIn(kDomainErrors),
                         [](const auto& info) { return std::string(info.param.name); });

void expect_problem_error(const std::string& problem, const std::string& needle,
                          const std::string& message) {
  const Domain d = parse(kBlocks);
  std::vector<Warning> w;
  try {
    parse_problem(problem, "p.pddl", d, w);
    ADD_FAILURE() << "expected " << message;
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              location_of("p.pddl", problem, needle) + ": error: " + message);
  }
}

TEST(PddlParser, ProblemErrors) {
  expect_problem_error(
      "(define (problem p) (:domain blocks) (:objects a - block)\n"
      " (:init (on a zz)) (:goal (clear a)))",
      "zz", "undefined object 'zz'");
  expect_problem_error(
      "(define (problem p) (:domain blocks) (:objects a - block)\n"
      " (:init (on Floor a)) (:goal (clear a)))",
      "Floor a", "argument 1 of predicate 'on' must be a block, but 'floor' is a table");
  expect_problem_error(
      "(define (problem p) (:domain blocks) (:objects a - block)\n"
      " (:init (under a)) (:goal (clear a)))",
      "under", "undefined predicate 'under'");
  expect_problem_error(
      "(define (problem p) (:domain blocks) (:objects a - block)\n"
      " (:init) (:goal (clear ?x)))",
      "?x", "undefined variable ?x (no variables are in scope)");
  expect_problem_error("(define (problem p) (:domain blocks) (:objects a - block)\n (:init))",
                       "(define", "the problem has no (:goal ...)");
  expect_problem_error("(define (problem p) (:domain blocks) (:objects a - vehicle) (:goal ()))",
                       "vehicle", "undefined type 'vehicle' (declare it in :types)");
  const std::string twice =
      "(define (problem p) (:domain blocks) (:init (= (moves) 1) (= (moves) 2))\n (:goal ()))";
  expect_problem_error(
      twice, "(= (moves) 2)",
      "this fluent is already initialised at " + location_of("p.pddl", twice, "(moves) 1"));
  expect_problem_error(
      "(define (problem p) (:domain blocks) (:init (at 10 (clear floor)))\n"
      " (:goal ()))",
      "(at 10", "timed initial literals (at time literal) are not supported");
}

TEST(PddlParser, TfdmQuirksAreWarnings) {
  const std::string domain = R"((define (domain q)
  (:requirements :typing :modules :fancy-stuff)
  (:types Crew - objects)
  (:modules (avail ?c - CrewMemeber conditionchecker available@libcrew.so))
  (:predicates (available ?c - Crew))
  (:functions (used ?c - Crew) (total-cost))
  (:action a :parameters (?c - Crew) :precondition ([avail ?c]) :effect (available ?c))))";
  std::vector<Warning> w;
  const Domain d = parse_domain(domain, "q.pddl", w);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0].str(), location_of("q.pddl", domain, ":fancy") +
                            ": warning: unknown requirement ':fancy-stuff' ignored");
  EXPECT_EQ(w[1].str(), location_of("q.pddl", domain, "objects") +
                            ": warning: type 'objects' is used as a supertype but never declared; "
                            "declaring it as a subtype of 'object' (TFD/M accepts this)");
  EXPECT_EQ(w[2].str(), location_of("q.pddl", domain, "CrewMemeber") +
                            ": warning: type 'CrewMemeber' is not declared; treating it as "
                            "'object' (TFD/M accepts this)");
  EXPECT_EQ(d.modules[0].params[0].types, (std::vector<int>{kObjectType}));
  EXPECT_TRUE(d.is_subtype(d.find_type("crew"), d.find_type("objects")));

  const std::string problem = R"((define (problem p) (:domain q) (:objects c1 - Crew)
  (:init (= (fuel c1) 3) (= (fuel c1 c1) 4))
  (:goal (available c1))))";
  std::vector<Warning> pw;
  const Problem p = parse_problem(problem, "p.pddl", d, pw);
  ASSERT_EQ(pw.size(), 2u);
  EXPECT_EQ(pw[0].str(), location_of("p.pddl", problem, "fuel") +
                             ": warning: function 'fuel' is not declared in the domain; its 2 "
                             "initial values are ignored (TFD/M accepts this)");
  // (total-cost) conventionally starts at 0, so only (used) is reported.
  EXPECT_EQ(pw[1].str(), location_of("q.pddl", domain, "(used") +
                             ": warning: function 'used' is never initialised in p.pddl; its "
                             "values are read as 0 (TFD/M behaviour)");
  EXPECT_TRUE(p.init_values.empty());
}

TEST(PddlParser, DurativeTimedForallAndConditionalEffects) {
  const std::string domain = R"((define (domain t)
  (:requirements :typing :durative-actions :numeric-fluents :conditional-effects)
  (:types loc)
  (:predicates (at ?l - loc) (seen ?l - loc) (lit ?l - loc))
  (:functions (cost ?a ?b - loc) (energy))
  (:modules (drive ?a ?b - loc cost costDrive@libtestModule.so))
  (:durative-action go
    :parameters (?a ?b - loc)
    :duration (and (>= ?duration (cost ?a ?b)) (<= ?duration [drive ?a ?b]))
    :condition (and (at start (at ?a)) (forall (?l - loc) (over all (not (lit ?l)))))
    :effect (and (at start (not (at ?a))) (at end (at ?b))
                 (forall (?l - loc) (when (at start (lit ?l)) (at end (seen ?l))))
                 (at end (decrease (energy) (* 2 ?duration)))))))";
  const Domain d = parse(domain);
  const Action& a = d.actions[0];
  ASSERT_EQ(a.duration.size(), 2u);
  EXPECT_EQ(a.duration[0].op, CompareOp::GreaterEq);
  EXPECT_EQ(a.duration[1].value.kind, NumericExpr::Kind::Module);
  ASSERT_EQ(a.conditions.size(), 2u);
  EXPECT_EQ(a.conditions[1].when, TimeSpec::OverAll);
  EXPECT_EQ(a.conditions[1].condition.kind, Condition::Kind::Forall);
  ASSERT_EQ(a.effects.size(), 2u);
  const Effect& end = a.effects[1].effect;
  ASSERT_EQ(end.children.size(), 3u);
  const Effect& forall = end.children[1];
  ASSERT_EQ(forall.kind, Effect::Kind::Forall);
  const Effect& when = forall.children[0];
  ASSERT_EQ(when.kind, Effect::Kind::When);
  EXPECT_EQ(when.condition_time, TimeSpec::AtStart);
  EXPECT_EQ(when.children[0].kind, Effect::Kind::Add);
  const Effect& dec = end.children[2];
  EXPECT_EQ(dec.kind, Effect::Kind::Decrease);
  EXPECT_EQ(dec.value.kind, NumericExpr::Kind::Mul);
  EXPECT_EQ(dec.value.children[1].kind, NumericExpr::Kind::Duration);
}

TEST(PddlParser, EveryNumericEffectImplyAndMaximize) {
  const std::string domain = R"((define (domain n)
  (:requirements :adl :numeric-fluents)
  (:predicates (on) (off))
  (:functions (f) (g))
  (:action a :parameters ()
    :precondition (imply (on) (and (> (f) (- 1)) (<= (/ (f) 2) (* (g) 3 1))))
    :effect (and (assign (f) 1) (increase (f) 2) (decrease (g) (f)) (scale-up (f) 3)
                 (scale-down (g) 2)))))";
  const Domain d = parse(domain);
  const Condition& pre = d.actions[0].conditions[0].condition;
  ASSERT_EQ(pre.kind, Condition::Kind::Imply);
  ASSERT_EQ(pre.children.size(), 2u);
  EXPECT_EQ(pre.children[1].children[0].op, CompareOp::Greater);
  EXPECT_EQ(pre.children[1].children[0].exprs[1].kind, NumericExpr::Kind::Neg);
  EXPECT_EQ(pre.children[1].children[1].exprs[1].children.size(), 3u);  // n-ary *
  const Effect& e = d.actions[0].effects[0].effect;
  ASSERT_EQ(e.children.size(), 5u);
  const Effect::Kind kinds[] = {Effect::Kind::Assign, Effect::Kind::Increase,
                                Effect::Kind::Decrease, Effect::Kind::ScaleUp,
                                Effect::Kind::ScaleDown};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(e.children[i].kind, kinds[i]) << i;
  std::vector<Warning> w;
  const Problem p = parse_problem(
      "(define (problem q) (:domain n) (:init (= (f) 0) (= (g) 1)) (:goal (on))\n"
      " (:metric MAXIMIZE (- (g) (total-time))))",
      "p.pddl", d, w);
  EXPECT_EQ(p.metric.direction, Metric::Direction::Maximize);
  EXPECT_EQ(p.metric.expr.children[1].kind, NumericExpr::Kind::TotalTime);
}

TEST(PddlParser, FileErrors) {
  std::vector<Warning> w;
  EXPECT_THROW(parse_domain_file("/nonexistent/domain.pddl", w), FileNotFoundError);
  try {
    parse_domain_file("/nonexistent/domain.pddl", w);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::NoInput);
  }
  EXPECT_THROW(parse_domain("", "empty.pddl", w), ParseError);
}

}  // namespace
}  // namespace attache::symbolic
