#include "app/commands/plan_scene_mode.h"

#include <atomic>
#include <cstdio>
#include <ostream>

#include "app/commands/json_measurements.h"
#include "app/commands/memory_limit.h"
#include "app/commands/option_checks.h"
#include "core/error.h"
#include "core/output_file.h"
#include "planner/integrated/integrated_planner.h"

namespace attache::cli {
namespace {

constexpr double kBytesPerMegabyte = 1024.0 * 1024.0;
constexpr int kJsonIndent = 2;

std::string fixed(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

ExitCode exit_code_for(const integrated::IntegratedResult& r) {
  switch (r.status) {
    case symbolic::SearchStatus::Solved:
      return r.valid || r.invalid_reason.empty() ? ExitCode::Success : ExitCode::Invalid;
    case symbolic::SearchStatus::Unsolvable:
      return ExitCode::NoSolution;
    case symbolic::SearchStatus::TimedOut:
      return ExitCode::TimedOut;
    case symbolic::SearchStatus::NodeLimit:
      return ExitCode::ResourceLimit;
    case symbolic::SearchStatus::Cancelled:
      return ExitCode::Cancelled;
  }
  return ExitCode::Internal;
}

void print_summary(const integrated::IntegratedResult& r, bool validated, std::ostream& err) {
  const integrated::IntegratedStats& s = r.stats;
  err << "status: " << symbolic::to_string(r.status) << " (" << r.algorithm << "), "
      << r.plan.size() << " steps\n";
  if (r.solved && validated) {
    err << "valid: " << (r.valid ? "yes" : "NO") << " (symbolic "
        << (r.symbolic_valid ? "ok" : "failed") << ", geometric "
        << (r.geometric_valid ? "ok" : "failed") << ": " << r.geometric.samples << " FCL samples";
    if (r.geometric.samples > 0 && r.geometric.min_clearance < r.geometric.clearance_range_end)
      err << ", min clearance " << fixed(r.geometric.min_clearance * 1000, 1) << " mm";
    else if (r.geometric.samples > 0)  // FCL measures exactly only this close (validator)
      err << ", min clearance > " << fixed(r.geometric.clearance_range_end * 1000, 1) << " mm";
    err << ")\n";
    if (!r.valid) err << "invalid: " << r.invalid_reason << "\n";
  }
  err << "time: total " << fixed(s.total_seconds) << " s = search " << fixed(s.search_seconds)
      << " + geometry " << fixed(s.geometry_seconds) << " + grounding "
      << fixed(s.grounding_seconds) << " + roadmap " << fixed(s.roadmap_seconds) << " + validation "
      << fixed(s.validation_seconds) << "\n";
  err << "cpu: total " << fixed(s.cpu_seconds) << " s = geometry " << fixed(s.geometry_cpu_seconds)
      << " + roadmap " << fixed(s.roadmap_cpu_seconds) << " + validation "
      << fixed(s.validation_cpu_seconds) << " (FCL " << fixed(s.geometric_validation_cpu_seconds)
      << ") + the rest\n";
  err << "geometric checks: " << s.geometric_checks << " (" << s.failed_checks
      << " failed); trajectory cache " << s.trajectory_cache_hits << " hits / "
      << s.trajectory_cache_misses << " misses; module calls " << s.module_calls << " ("
      << s.relaxed_calls << " relaxed heuristic questions, " << s.planner_cache_hits
      << " answered from the planner's memo)\n";
  if (s.timed_out_calls > 0)
    err << "warning: " << s.timed_out_calls
        << " geometric call(s) cut by the per-call CPU-time limit (module option budget=); "
           "this run may differ from another with the same seed\n";
  err << "search: " << s.expanded << " expanded, " << s.generated << " generated; roadmap "
      << s.roadmap_nodes << " nodes, " << s.roadmap_edges << " edges; peak memory "
      << fixed(double(s.peak_memory_bytes) / kBytesPerMegabyte, 1) << " MB ("
      << fixed(double(s.search_peak_memory_bytes) / kBytesPerMegabyte, 1)
      << " MB before validation)\n";
}

}  // namespace

void add_scene_plan_options(CLI::App& plan, ScenePlanOptions& o) {
  plan.add_option("--scene", o.scene, "Integrated mode: plan in this scene (YAML)");
  plan.add_option("--goal", o.goal,
                  "Goal for --scene, e.g. \"(and (on red_box table2_p1))\" (default: the scene's)");
  plan.add_option("--problem", o.problem,
                  "Integrated mode: a manipulation problem file (its scene, or --scene's)");
  plan.add_option("--out", o.out, "Write plan.json (trajectories, poses, statistics) to FILE");
  plan.add_option("--seed", o.seed, "Seed of the geometric planner (default: the problem's)")
      ->check(non_negative_number());
  plan.add_option("--budget", o.budget, "Seconds per geometric call (default: the problem's)")
      ->check(non_negative_number());
  plan.add_option("--threads", o.threads, "Roadmap threads (0: all cores; default: the problem's)")
      ->check(non_negative_number());
  plan.add_flag("--no-validate", o.no_validate, "Skip the symbolic and geometric plan validation");
  plan.add_flag("--informed,!--no-informed", o.informed,
                "Geometric knowledge in the heuristic (default; --no-informed: the paper's blind "
                "heuristic): place occupancy from the scene "
                "(scenes/domains/manipulation_informed.pddl) and the grasps that failed");
}

bool scene_plan_requested(const ScenePlanOptions& o) {
  return !o.scene.empty() || !o.problem.empty();
}

int run_scene_plan(const ScenePlanOptions& o, const std::string& search, double time_limit,
                   std::int64_t node_limit, const std::vector<std::string>& module_path, bool json,
                   std::ostream& out, std::ostream& err) {
  if (!o.goal.empty() && !o.problem.empty())
    throw UsageError("plan: --goal and --problem exclude each other (the problem has its goal)");
  if (!o.goal.empty() && o.scene.empty()) throw UsageError("plan: --goal needs --scene");
  // Planning takes minutes: find an unusable --out before it, not after.
  if (!o.out.empty()) check_output_writable(o.out);
  integrated::IntegratedOptions io;
  io.search = search;
  io.time_limit_seconds = time_limit;
  io.node_limit = node_limit;
  io.module_path = module_path;
  io.validate = !o.no_validate;
  io.informed = o.informed;
  if (o.seed >= 0) io.seed = static_cast<std::uint64_t>(o.seed);
  if (o.budget > 0) io.call_budget_seconds = o.budget;
  if (o.threads >= 0) io.threads = static_cast<unsigned>(o.threads);
  std::atomic<bool> memory_cancel{false};
  io.cancel = &memory_cancel;
  integrated::IntegratedResult r;
  bool memory_exceeded = false;
  std::string memory_message;
  {
    const MemoryLimit memory(o.memory_limit_mb, [&memory_cancel] { memory_cancel.store(true); });
    if (!o.problem.empty()) {
      io.scene_override = o.scene;
      r = integrated::plan_problem_file(o.problem, io);
    } else {
      r = integrated::plan_scene_goal(o.scene, o.goal, io);
    }
    memory_exceeded = memory.exceeded();
    memory_message = memory.message();
  }
  if (memory_exceeded) {
    // Whatever the planner returned after the cancellation is partial: no plan.json.
    if (json) {
      out << "{\"status\": \"memory-limit\", \"solved\": false, \"error\": \"" << memory_message
          << "\"}\n";
    } else {
      err << "plan: " << memory_message << "; planning stopped\n";
    }
    return static_cast<int>(ExitCode::ResourceLimit);
  }
  if (!o.out.empty()) {
    const std::string text = integrated::plan_json(r, kJsonIndent);
    write_file_atomically(o.out,
                          (o.reproducible ? strip_measurements(text, kJsonIndent) : text) + "\n");
  }
  if (json) {
    const std::string text = integrated::plan_json(r, kJsonIndent, false);
    out << (o.reproducible ? strip_measurements(text, kJsonIndent) : text) << "\n";
  } else {
    for (const std::string& w : r.warnings) err << "warning: " << w << "\n";
    out << integrated::ipc_plan_text(r);
    print_summary(r, !o.no_validate, err);
  }
  return static_cast<int>(exit_code_for(r));
}

}  // namespace attache::cli
