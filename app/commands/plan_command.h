#pragma once
// `attache-cli plan DOMAIN PROBLEM [--search portfolio|lazy-gbfs|gbfs|wastar:W[(ff,goalcount)]]
//  [--restart-after N] [--restart-stall N] [--time-limit S] [--node-limit N] [--module-path DIR]...
//  [--no-module-cache] [--json]`
//
// Solves a PDDL/M task with the symbolic planner (planner/symbolic/planner.h). Output: the plan
// in IPC format on stdout (pipe it to `attache-cli validate DOMAIN PROBLEM -`), statistics on
// stderr; with --json one JSON object holding both on stdout. Exit codes (README "Exit codes"):
// 0 solved, 1 proven unsolvable, 2 time limit, 3 node or memory limit, 4 cancelled, 64 bad flags,
// 65 malformed domain/problem, 66 unreadable file, 67 module library/symbol missing.
//
// Extension point for the scene mode (`plan --scene S --goal G`): add the flags to
// PlanCommandOptions and to add_plan_command(), build Domain/Problem from the scene, and call
// run_plan_task() — it does the planning and all printing.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "planner/symbolic/pddl_ast.h"

namespace attache::cli {

/// The DOMAIN PROBLEM mode's search configuration (planner/symbolic/planner.h).
inline constexpr const char* kDefaultSearch = "portfolio";

struct PlanCommandOptions {
  std::string domain;   ///< DOMAIN positional (optional so other modes can replace it)
  std::string problem;  ///< PROBLEM positional
  std::string search;   ///< empty: the mode's default, kDefaultSearch here, lazy-gbfs for --scene
  std::int64_t restart_after = -1;  ///< --restart-after; < 0: the configuration's own
  std::int64_t restart_stall = -1;  ///< --restart-stall; < 0: the configuration's own
  double time_limit = 0.0;          ///< seconds, <= 0: none
  std::int64_t node_limit = 0;      ///< expansions, <= 0: none
  std::vector<std::string> module_path;
  bool no_module_cache = false;
  bool json = false;
  double memory_limit_mb = 0;  ///< resident memory limit (app/commands/memory_limit.h); 0: none
  bool reproducible = false;   ///< JSON without measured times/memory (json_measurements.h)
};

/// Parses DOMAIN and PROBLEM and runs run_plan_task. Throws attache::Error for bad input.
int run_plan(const PlanCommandOptions& options, std::ostream& out, std::ostream& err);

/// Plans `problem` over `domain` with the options' search settings, prints plan and statistics
/// (or JSON) and returns the exit code. `warnings` (from parsing) are printed to `err` first.
int run_plan_task(const symbolic::Domain& domain, const symbolic::Problem& problem,
                  const std::vector<symbolic::Warning>& warnings, const PlanCommandOptions& options,
                  std::ostream& out, std::ostream& err);

}  // namespace attache::cli
