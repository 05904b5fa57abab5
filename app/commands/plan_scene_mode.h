#pragma once
// The integrated mode of `attache-cli plan` (planner/integrated):
//   attache-cli plan --scene SCENE [--goal "(and (on red_box table2_p1))"]
//   attache-cli plan --problem FILE [--scene SCENE]      (SCENE replaces the problem's scene)
//   common: [--out plan.json] [--json] [--seed S] [--budget S] [--threads N] [--no-validate]
// The symbolic plan goes to stdout (IPC format), validation and statistics to stderr; --json
// prints one object (solved, valid, plan, stats, validation) instead; --out writes plan.json
// with every step's trajectory and the poses after each step. Exit codes: 0 solved and valid,
// 1 unsolvable, 2 time limit, 3 node or memory limit, 4 cancelled, 5 plan failed validation,
// 64–73 bad input. --out is checked before planning and written atomically (core/output_file.h),
// not at all when the memory limit stopped planning.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace attache::cli {

struct ScenePlanOptions {
  std::string scene;
  std::string goal;
  std::string problem;
  std::string out;
  bool json = false;
  std::int64_t seed = -1;  ///< < 0: the problem's
  double budget = 0;       ///< per geometric call [s]; 0: the problem's
  int threads = -1;        ///< roadmap threads; < 0: the problem's
  bool no_validate = false;
  bool informed = true;
  double memory_limit_mb = 0;  ///< plan's --memory-limit (app/commands/memory_limit.h); 0: none
  bool reproducible = false;   ///< plan's --reproducible (app/commands/json_measurements.h)
};

/// Adds --scene, --goal, --problem, --out, --seed, --budget, --threads, --no-validate to the
/// plan subcommand (--json, --search, --time-limit, --node-limit, --module-path are its own).
void add_scene_plan_options(CLI::App& plan, ScenePlanOptions& options);

/// True when the integrated mode was asked for (--scene or --problem given).
bool scene_plan_requested(const ScenePlanOptions& options);

/// Runs the integrated planner and prints the result. Throws attache::Error for bad input.
int run_scene_plan(const ScenePlanOptions& options, const std::string& search, double time_limit,
                   std::int64_t node_limit, const std::vector<std::string>& module_path, bool json,
                   std::ostream& out, std::ostream& err);

}  // namespace attache::cli
