#pragma once
// Helpers for the search-side tests: parse inline PDDL, ground it, find atoms and operators by
// name, and replay plans independently of the search.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "planner/symbolic/eager_search.h"
#include "planner/symbolic/ff_heuristic.h"
#include "planner/symbolic/grounder.h"
#include "planner/symbolic/operator_applier.h"
#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/plan_reader.h"
#include "planner/symbolic/plan_validator.h"
#include "planner/symbolic/planner.h"
#include "planner/symbolic/state.h"
#include "planner/symbolic/successor_generator.h"
#include "planner/symbolic/task.h"
#include "tests/test_data.h"

namespace attache::symbolic::test {

/// A parsed and grounded task held together (the task refers to names of the lifted one).
struct Grounded {
  Domain domain;
  Problem problem;
  GroundTask task;
  GroundingStats stats;
  std::vector<Warning> warnings;
};

inline Grounded ground_text(const std::string& domain, const std::string& problem,
                            const std::string& file = "test-domain.pddl") {
  Grounded g;
  g.domain = parse_domain(domain, file, g.warnings);
  g.problem = parse_problem(problem, "test-problem.pddl", g.domain, g.warnings);
  g.task = ground(g.domain, g.problem, g.warnings, &g.stats);
  return g;
}

inline Grounded ground_files(const std::string& domain, const std::string& problem) {
  Grounded g;
  g.domain = parse_domain_file(domain, g.warnings);
  g.problem = parse_problem_file(problem, g.domain, g.warnings);
  g.task = ground(g.domain, g.problem, g.warnings, &g.stats);
  return g;
}

/// Atom id of "(pred a b)" or -1.
inline AtomId find_atom(const GroundTask& t, const std::string& name) {
  for (AtomId a = 0; a < t.num_atoms(); ++a) {
    if (t.atom_string(a) == name) return a;
  }
  return -1;
}

/// Operator ids named `name` ("(move a b)"); disjunctive preconditions give several.
inline std::vector<OperatorId> find_operators(const GroundTask& t, const std::string& name) {
  std::vector<OperatorId> out;
  for (OperatorId o = 0; o < t.num_operators(); ++o) {
    if (t.operators[o].name == name) out.push_back(o);
  }
  return out;
}

/// Applies `plan` from the initial state with the applier (propositional preconditions are
/// checked here, not by a successor generator) and returns whether it ends in a goal state.
inline bool replay_reaches_goal(const GroundTask& t, const std::vector<OperatorId>& plan,
                                ModuleOracle* modules = nullptr) {
  StateLayout layout(t);
  StateBuffer s = make_initial_state(t, &layout);
  StateBuffer next(&layout);
  OperatorApplier applier(t, layout, modules);
  for (OperatorId o : plan) {
    const GroundOperator& op = t.operators[o];
    for (AtomId a : op.pre_pos) {
      if (!s.atom(a)) return false;
    }
    for (AtomId a : op.pre_neg) {
      if (s.atom(a)) return false;
    }
    if (!applier.apply(op, s.view(), next, nullptr)) return false;
    s.assign(next.data());
  }
  for (AtomId a : t.goal_pos) {
    if (!s.atom(a)) return false;
  }
  for (AtomId a : t.goal_neg) {
    if (s.atom(a)) return false;
  }
  return true;
}

/// Driving between places along static roads; (visited ?p) records every place reached.
inline const char* const kRoads = R"(
(define (domain roads)
  (:requirements :strips :typing)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place) (visited ?p - place))
  (:action drive
    :parameters (?a ?b - place)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (visited ?b))))
)";

/// Gripper (IPC 1998), read from tests/data/pddl/gripper.pddl (the CLI tests plan on it too).
using attache::test::gripper_domain;

/// `balls` balls from the first of `rooms` rooms (rooma, roomb, ...) to the last.
inline std::string gripper_problem(int balls, int rooms = 2) {
  std::string room_objs, objs, init, goal;
  for (int r = 0; r < rooms; ++r) room_objs += std::string(" room") + static_cast<char>('a' + r);
  const std::string last = std::string("room") + static_cast<char>('a' + rooms - 1);
  for (int i = 1; i <= balls; ++i) {
    const std::string b = "b" + std::to_string(i);
    objs += " " + b;
    init += " (at " + b + " rooma)";
    goal += " (at " + b + " " + last + ")";
  }
  return "(define (problem g) (:domain gripper) (:objects" + room_objs + " - room" + objs +
         " - ball left right - gripper) (:init (at-robby rooma) (free left) (free right)" + init +
         ") (:goal (and" + goal + ")))";
}

/// One eager search with FF (`cost`) as its only heuristic and the other options of `o`.
struct EagerRun {
  SearchStatus status;
  std::vector<OperatorId> plan;
  SearchStatistics stats;
};

inline EagerRun run_eager_ff(const GroundTask& t, EagerSearchOptions o, HeuristicCost cost,
                             ModuleOracle* modules = nullptr, const SearchLimits& limits = {}) {
  const SuccessorGenerator gen(t);
  FFHeuristic ff(t, cost, modules);
  o.heuristics = {&ff};
  EagerSearch e(t, gen, modules, limits, o);
  EagerRun r;
  r.status = e.run();
  r.plan = e.plan();
  r.stats = e.statistics();
  return r;
}

/// The validator's verdict on `r`'s steps after formatting them as an IPC plan and reading it
/// back; `modules` (init() called) for domains with modules.
inline ValidationResult validate_steps(const Grounded& g, const PlanResult& r,
                                       ModuleRuntime* modules = nullptr) {
  const Plan plan = read_plan(format_ipc_plan(r), "plan.txt", g.domain, g.problem);
  return PlanValidator(g.domain, g.problem, modules).validate(plan);
}

/// The same for a bare operator sequence from a search engine, every step of duration
/// kPlainActionDuration.
inline ValidationResult validate_ops(const Grounded& g, const std::vector<OperatorId>& ops,
                                     ModuleRuntime* modules = nullptr) {
  PlanResult r;
  double t = 0.0;
  for (OperatorId o : ops) {
    const GroundOperator& op = g.task.operators[o];
    if (op.artificial) continue;
    PlannedStep s;
    s.op = o;
    s.name = op.name;
    s.start = t;
    s.duration = kPlainActionDuration;
    t += s.duration;
    r.steps.push_back(s);
  }
  return validate_steps(g, r, modules);
}

}  // namespace attache::symbolic::test
