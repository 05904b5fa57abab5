#pragma once
// Helpers for the search-side tests: parse inline PDDL, ground it, find atoms and operators by
// name, and replay plans independently of the search.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "planner/symbolic/grounder.h"
#include "planner/symbolic/operator_applier.h"
#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/state.h"
#include "planner/symbolic/task.h"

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

}  // namespace attache::symbolic::test
