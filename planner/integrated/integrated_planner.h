#pragma once
// The paper's system in one call: the symbolic planner (planner/symbolic/planner.h) searching the
// manipulation domain with the geometric modules of libattache_manipulation.so, then every plan
// validated symbolically (planner/symbolic/plan_validator.h re-checks every condition, module
// conditions included) and geometrically (GeometricValidator: dense FCL check of every
// trajectory against the world as the plan left it).
//
//   IntegratedOptions o;
//   o.progress = [](const IntegratedProgress& p) { ... };   // on the planning thread
//   o.cancel = &flag;                                         // std::atomic<bool>, any thread
//   IntegratedResult r = plan_scene_goal("scenes/tables.yaml", "(on red_box table2_p1)", o);
//   if (r.solved && r.valid) write_plan_json(r, "plan.json");
//
// One run at a time per process: the module library keeps its geometric session in global
// state (as TFD/M modules do), so calls serialise on an internal mutex.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planner/integrated/geometric_validator.h"
#include "planner/integrated/plan_geometry.h"
#include "planner/symbolic/search_common.h"

namespace attache::integrated {

/// What the progress callback sees: once as each phase begins, and four times a second of search.
struct IntegratedProgress {
  /// "roadmap" (grounding and the initial roadmap, before the search), "search" (symbolic search
  /// with its geometric checks), "validation" (symbolic and dense FCL check of the plan).
  std::string phase = "search";
  std::int64_t expanded = 0;
  long module_calls = 0;  ///< geometric checker and applicator calls so far (no relaxed ones)
  double elapsed_seconds = 0;
};

struct IntegratedOptions {
  std::string domain;          ///< empty: the bundled scenes/domains/manipulation.pddl
  std::string scene_override;  ///< run against this scene instead of the problem's (same objects)
  std::optional<std::uint64_t> seed;          ///< override the problem's seed
  std::optional<double> call_budget_seconds;  ///< override the per-call budget
  std::optional<double> safety_distance;      ///< [m] override the module option safety=
  std::optional<unsigned> threads;            ///< roadmap threads (module option threads=)
  std::string search = "lazy-gbfs";           ///< as `plan --search`
  double time_limit_seconds = 0;              ///< <= 0: none
  std::int64_t node_limit = 0;                ///< <= 0: none
  std::vector<std::string> module_path;       ///< extra folders for module libraries
  bool validate = true;                       ///< symbolic + geometric validation
  /// Geometric knowledge in the heuristic (default): the informed domain
  /// (manipulation_informed.pddl) with (free ?p) facts computed from the scene's geometry
  /// (occupancy.h), and relaxed module answers from the grasps that failed (knowledge=1).
  /// Off: the paper's blind heuristic (manipulation.pddl, knowledge=0).
  bool informed = true;
  /// Set from any thread to cancel (search and running motion queries stop soon after).
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const IntegratedProgress&)> progress;
};

struct IntegratedStats {
  double total_seconds = 0;     ///< whole call, validation included
  double planning_seconds = 0;  ///< grounding + search + modules
  double grounding_seconds = 0;
  double search_seconds = 0;      ///< symbolic search without module time
  double geometry_seconds = 0;    ///< inside the geometric modules (motion planning)
  double roadmap_seconds = 0;     ///< initial roadmap (built at the module's init)
  double validation_seconds = 0;  ///< symbolic + geometric validation
  /// Process CPU time (all threads) of the whole call and of its phases: what a run costs on
  /// one core when wall-clock times are inflated by other load.
  double cpu_seconds = 0;
  double roadmap_cpu_seconds = 0;               ///< initial roadmap (built at the module's init)
  double geometry_cpu_seconds = 0;              ///< inside the geometric checkers (motion queries)
  double validation_cpu_seconds = 0;            ///< symbolic + geometric validation
  double geometric_validation_cpu_seconds = 0;  ///< the dense FCL check alone
  std::int64_t expanded = 0, generated = 0, evaluated = 0;
  /// Calls into modules made by the search (all four), the heuristic's relaxed questions
  /// included: relaxed_calls of them are answered without geometry; geometric_checks below are
  /// the calls that reached the geometric modules.
  long module_calls = 0;
  long relaxed_calls = 0;          ///< heuristic (relaxed) checker calls: no motion planning
  long planner_cache_hits = 0;     ///< module answers the search reused (memoization)
  long geometric_checks = 0;       ///< transit + transfer checks that reached the module
  long failed_checks = 0;          ///< ... that found no motion
  long trajectory_cache_hits = 0;  ///< applicator/replay calls served from the checker cache
  long trajectory_cache_misses = 0;
  /// Geometric calls cut by the per-call CPU-time safety limit (module option budget=): their
  /// failure does not come from the work budget, so the run may not repeat for its seed.
  long timed_out_calls = 0;
  /// Places the modules' relaxed check never routes a put-down through (informed runs: neither
  /// free initially nor any object's initial place; module option informed=1).
  int never_free_places = 0;
  int roadmap_nodes = 0, roadmap_edges = 0;
  std::size_t peak_memory_bytes = 0;         ///< process high-water mark
  std::size_t search_peak_memory_bytes = 0;  ///< ... when the search ended (before validation)
};

struct IntegratedResult {
  symbolic::SearchStatus status = symbolic::SearchStatus::Unsolvable;
  bool solved = false;
  bool valid = false;  ///< solved and both validations passed
  bool symbolic_valid = false;
  bool geometric_valid = false;
  std::string invalid_reason;     ///< why not valid (first failure)
  std::vector<std::string> plan;  ///< "(pick-up red_box table1_p1 top_0)"
  std::vector<double> starts, durations;
  PlanGeometry geometry;
  GeometricValidation geometric;
  IntegratedStats stats;
  std::vector<std::string> warnings;
  std::string problem_name;
  std::string problem_file;  ///< "" for generated problems
  std::string scene_file;    ///< resolved scene the modules planned in
  std::string algorithm;
  std::uint64_t seed = 0;
};

/// Plans a written problem. Throws attache::Error for bad input (files, names, module library).
IntegratedResult plan_problem_file(const std::string& problem_path,
                                   const IntegratedOptions& options);

/// Generates the problem from the scene and a goal formula (problem_generator.h) and plans it.
/// A goal that does not parse is reported located in the goal text ("--goal:1:COL").
IntegratedResult plan_scene_goal(const std::string& scene_path, const std::string& goal,
                                 const IntegratedOptions& options);

/// The plan.json document (docs/integration.md): plan, every step's trajectory, poses after each
/// step, validation and statistics. `indent` < 0: compact. Without `geometry` the per-step
/// trajectories and poses are left out (the `--json` summary).
std::string plan_json(const IntegratedResult& result, int indent = 2, bool geometry = true);

/// The plan as IPC text ("0.000: (pick-up ...) [1.000]").
std::string ipc_plan_text(const IntegratedResult& result);

}  // namespace attache::integrated
