#pragma once
// Reads plans in the IPC format every PDDL planner prints and VAL reads:
//
//   ; comments run to the end of the line
//   0.000: (pick-up box1 table1 g0) [1.000]
//   1.000: (move-arm table1 table2) [2.500]
//   (drive truck1 depot1 market1)            <- classical plans: time and duration optional
//
// Names are case-insensitive and resolved against the domain and problem; an unknown action or
// object, a wrong number of arguments or a malformed line is a ParseError at the offending token
// (file:line:column). Whether the steps are applicable is the plan validator's business
// (planner/symbolic/plan_validator.h).

#include <string>
#include <vector>

#include "planner/symbolic/pddl_ast.h"

namespace attache::symbolic {

/// One step of a plan as written.
struct PlanStep {
  int action = -1;        ///< Domain::actions index
  std::vector<int> args;  ///< Problem::objects indices, one per action parameter
  bool has_start = false;
  double start = 0.0;  ///< the "t:" prefix, if has_start
  bool has_duration = false;
  double duration = 0.0;  ///< the "[d]" suffix, if has_duration
  SourceLocation where;   ///< the step's first token
};

struct Plan {
  std::string file;
  std::vector<PlanStep> steps;
};

/// Parses plan text. `file` is used in locations. Throws ParseError.
Plan read_plan(const std::string& text, const std::string& file, const Domain& domain,
               const Problem& problem);
/// Reads and parses a plan file; throws FileNotFoundError or ParseError.
Plan read_plan_file(const std::string& path, const Domain& domain, const Problem& problem);

/// "(pick-up box1 table1 g0)" — the ground action, lower-case names.
std::string step_action_string(const Domain& domain, const Problem& problem, const PlanStep& step);

/// One IPC plan line without newline: "0.000: (pick-up box1 table1 g0) [1.000]" (three decimals,
/// as TFD/M and the examples print them).
std::string format_ipc_step(const Domain& domain, const Problem& problem, double start,
                            const PlanStep& step, double duration);

}  // namespace attache::symbolic
