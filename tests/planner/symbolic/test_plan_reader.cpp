#include <gtest/gtest.h>

#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/plan_reader.h"
#include "tests/planner/symbolic/pddl_test_util.h"

namespace attache::symbolic {
namespace {

using test::location_of;

const char* const kDomain = R"((define (domain d)
  (:requirements :typing :durative-actions)
  (:types box place grasp)
  (:predicates (on ?b - box ?p - place))
  (:durative-action pick-up :parameters (?b - box ?p - place ?g - grasp)
    :duration (= ?duration 1) :condition (at start (on ?b ?p)) :effect (at end (not (on ?b ?p))))
  (:action wait :parameters ()))
)";
const char* const kProblem = R"((define (problem p) (:domain d)
  (:objects box1 - box table1 - place g0 - grasp) (:init (on box1 table1)) (:goal (and))))";

struct Fixture {
  std::vector<Warning> w;
  Domain domain = parse_domain(kDomain, "d.pddl", w);
  Problem problem = parse_problem(kProblem, "p.pddl", domain, w);
};

void expect_plan_error(const std::string& plan, const std::string& needle,
                       const std::string& message) {
  Fixture f;
  try {
    read_plan(plan, "plan.txt", f.domain, f.problem);
    ADD_FAILURE() << "expected: " << message;
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), location_of("plan.txt", plan, needle) + ": error: " + message);
    EXPECT_EQ(e.code(), ExitCode::DataError);
  }
}

TEST(PlanReader, IpcFormatWithTimesDurationsAndComments) {
  Fixture f;
  const std::string text =
      "; found by attache\n"
      "0.000: (pick-up box1 table1 g0) [1.000]\n"
      "1.5 : (PICK-UP Box1 TABLE1 g0)   [2]  ; case-insensitive, spaced colon\n"
      "(wait)\n";
  const Plan plan = read_plan(text, "plan.txt", f.domain, f.problem);
  ASSERT_EQ(plan.steps.size(), 3u);
  const PlanStep& a = plan.steps[0];
  EXPECT_EQ(a.action, f.domain.find_action("pick-up"));
  EXPECT_EQ(a.args,
            (std::vector<int>{f.problem.find_object("box1"), f.problem.find_object("table1"),
                              f.problem.find_object("g0")}));
  EXPECT_TRUE(a.has_start);
  EXPECT_EQ(a.start, 0.0);
  EXPECT_TRUE(a.has_duration);
  EXPECT_EQ(a.duration, 1.0);
  EXPECT_EQ(a.where.str(), "plan.txt:2:1");
  EXPECT_EQ(plan.steps[1].start, 1.5);
  EXPECT_EQ(plan.steps[1].duration, 2.0);
  EXPECT_EQ(plan.steps[1].args, a.args);
  EXPECT_FALSE(plan.steps[2].has_start);
  EXPECT_FALSE(plan.steps[2].has_duration);
  EXPECT_TRUE(plan.steps[2].args.empty());
  EXPECT_EQ(format_ipc_step(f.domain, f.problem, 1.5, plan.steps[1], 2.0),
            "1.500: (pick-up box1 table1 g0) [2.000]");
}

TEST(PlanReader, EmptyPlanIsAPlan) {
  Fixture f;
  EXPECT_TRUE(read_plan("; nothing to do\n", "plan.txt", f.domain, f.problem).steps.empty());
}

TEST(PlanReader, LocatedErrors) {
  expect_plan_error("0.000: (pick-up box1 table1 g0) [1.000]\n0.000: (drop box1)\n", "drop",
                    "undefined action 'drop' (the domain 'd' declares no such action)");
  expect_plan_error("0: (pick-up box1 table2 g0)\n", "table2", "undefined object 'table2'");
  expect_plan_error("0: (pick-up box1 table1)\n", "pick-up",
                    "action 'pick-up' takes 3 arguments, got 2");
  expect_plan_error("0: (wait box1)\n", "wait", "action 'wait' takes 0 arguments, got 1");
  expect_plan_error("0: (pick-up box1 table1 g0) [soon]\n", "soon",
                    "expected a non-negative duration inside [ ], found 'soon'");
  expect_plan_error("-1: (wait)\n", "-1:",
                    "expected a plan step such as '0.000: (action args) [duration]', found '-1:'");
  expect_plan_error("step one: (wait)\n", "step",
                    "expected a plan step such as '0.000: (action args) [duration]', found "
                    "'step'");
  expect_plan_error("0.5 (wait)\n", "(wait", "expected ':' after the start time, found '('");
  expect_plan_error("0: ((wait))\n", "(wait", "expected an action name, found '('");
}

TEST(PlanReader, UnbalancedParenthesesAreLexerErrors) {
  Fixture f;
  try {
    read_plan("0: (wait\n", "plan.txt", f.domain, f.problem);
    ADD_FAILURE() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "plan.txt:1:4: error: unexpected end of file: this '(' is never closed");
  }
  try {
    read_plan("0: (pick-up box1 table1 g0) [1\n", "plan.txt", f.domain, f.problem);
    ADD_FAILURE() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "plan.txt:2:1: error: expected ']' after the duration, found the end of the file");
  }
}

TEST(PlanReader, MissingFile) {
  Fixture f;
  EXPECT_THROW(read_plan_file("/nonexistent/plan.txt", f.domain, f.problem), FileNotFoundError);
}

}  // namespace
}  // namespace attache::symbolic
