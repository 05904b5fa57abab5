#include "app/commands/plan_command.h"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "app/commands/command.h"
#include "app/commands/json_measurements.h"
#include "app/commands/memory_limit.h"
#include "app/commands/option_checks.h"
#include "app/commands/plan_scene_mode.h"
#include "core/error.h"
#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/planner.h"

namespace attache::cli {
namespace {

using namespace attache::symbolic;

constexpr int kJsonIndent = 2;
constexpr double kBytesPerMegabyte = 1024.0 * 1024.0;

ExitCode exit_code_for(SearchStatus s) {
  switch (s) {
    case SearchStatus::Solved:
      return ExitCode::Success;
    case SearchStatus::Unsolvable:
      return ExitCode::NoSolution;
    case SearchStatus::TimedOut:
      return ExitCode::TimedOut;
    case SearchStatus::NodeLimit:
      return ExitCode::ResourceLimit;
    case SearchStatus::Cancelled:
      return ExitCode::Cancelled;
  }
  return ExitCode::Internal;
}

const char* cost_kind_name(CostKind k) {
  switch (k) {
    case CostKind::Unit:
      return "unit";
    case CostKind::TotalTime:
      return "total-time";
    case CostKind::Metric:
      return "metric";
  }
  return "?";
}

std::string fixed(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

nlohmann::json to_json(const PlanResult& r) {
  nlohmann::json steps = nlohmann::json::array();
  for (const PlannedStep& s : r.steps) {
    steps.push_back({{"start", s.start}, {"action", s.name}, {"duration", s.duration}});
  }
  nlohmann::json modules = nlohmann::json::array();
  for (const ModuleReport& m : r.modules) {
    modules.push_back({{"module", m.name},
                       {"library", m.library},
                       {"lookups", m.lookups},
                       {"calls", m.calls},
                       {"cache_hits", m.cache_hits},
                       {"failures", m.failures},
                       {"seconds", m.seconds}});
  }
  const SearchStatistics& s = r.search;
  return {{"status", to_string(r.status)},
          {"algorithm", r.algorithm},
          {"plan", steps},
          {"plan_text", format_ipc_plan(r)},
          {"length", r.steps.size()},
          {"cost", r.cost},
          {"cost_kind", cost_kind_name(r.cost_kind)},
          {"makespan", r.makespan},
          {"statistics",
           {{"expanded", s.expanded},
            {"generated", s.generated},
            {"evaluated", s.evaluated},
            {"dead_ends", s.dead_ends},
            {"reopened", s.reopened},
            {"registered_states", s.registered_states},
            {"rejected_by_conditions", s.rejected_by_conditions},
            {"restarts", s.restarts},
            {"deferred", s.deferred},
            {"lookahead_states", s.lookahead_states},
            {"retired_heuristics", s.retired_heuristics},
            {"initial_h", s.initial_h},
            {"grounding_seconds", r.grounding_seconds},
            {"search_seconds", r.search_seconds},
            {"module_seconds", r.module_seconds},
            {"total_seconds", r.total_seconds},
            {"peak_memory_bytes", r.peak_memory_bytes}}},
          {"grounding",
           {{"operators", r.grounding.operators},
            {"reachable_atoms", r.grounding.reachable_atoms},
            {"static_atoms", r.grounding.static_atoms},
            {"state_fluents", r.grounding.state_fluents},
            {"module_calls", r.grounding.module_calls}}},
          {"modules", modules},
          {"warnings", r.warnings}};
}

void print_statistics(const PlanResult& r, std::ostream& err) {
  const SearchStatistics& s = r.search;
  err << "status: " << to_string(r.status) << " (" << r.algorithm << ")\n";
  if (r.status == SearchStatus::Solved) {
    err << "plan: " << r.steps.size() << " steps, cost " << fixed(r.cost) << " ("
        << cost_kind_name(r.cost_kind) << "), makespan " << fixed(r.makespan) << "\n";
  }
  err << "grounding: " << r.grounding.operators << " operators, " << r.grounding.reachable_atoms
      << " reachable atoms, " << r.grounding.state_fluents << " state fluents, "
      << r.grounding.module_calls << " module calls\n";
  err << "search: " << s.expanded << " expanded, " << s.generated << " generated, " << s.evaluated
      << " evaluated, " << s.dead_ends << " dead ends";
  if (s.restarts > 0) err << ", " << s.restarts << " restart";
  if (s.retired_heuristics > 0) err << ", goal count dropped (many dead ends)";
  err << "\n";
  err << "time: grounding " << fixed(r.grounding_seconds) << " s, search "
      << fixed(r.search_seconds) << " s, modules " << fixed(r.module_seconds) << " s, total "
      << fixed(r.total_seconds) << " s; peak memory "
      << fixed(double(r.peak_memory_bytes) / kBytesPerMegabyte, 1) << " MB\n";
  for (const ModuleReport& m : r.modules) {
    err << "module " << m.name << ": " << m.calls << " calls, " << m.cache_hits << " cache hits, "
        << m.failures << " failures, " << fixed(m.seconds) << " s\n";
  }
}

}  // namespace

int run_plan_task(const Domain& domain, const Problem& problem,
                  const std::vector<Warning>& warnings, const PlanCommandOptions& o,
                  std::ostream& out, std::ostream& err) {
  PlannerOptions po;
  parse_search_algorithm(o.search.empty() ? kDefaultSearch : o.search, po);
  if (o.restart_after >= 0) po.restart_after_expansions = o.restart_after;
  if (o.restart_stall >= 0) po.restart_stall_expansions = o.restart_stall;
  po.limits.time_limit_seconds = o.time_limit;
  po.limits.node_limit = o.node_limit;
  po.module_path.dirs = o.module_path;
  po.memoize_modules = !o.no_module_cache;
  for (const Warning& w : warnings) err << w.str() << "\n";
  CancellationToken memory_cancel;
  po.limits.cancel = &memory_cancel;
  PlanResult r;
  bool memory_exceeded = false;
  std::string memory_message;
  {
    const MemoryLimit memory(o.memory_limit_mb, [&memory_cancel] { memory_cancel.cancel(); });
    r = plan(domain, problem, po);
    memory_exceeded = memory.exceeded() && r.status == SearchStatus::Cancelled;
    memory_message = memory.message();
  }
  if (memory_exceeded) {
    if (o.json) {
      nlohmann::json j = to_json(r);
      j["status"] = "memory-limit";
      j["error"] = memory_message;
      out << j.dump(kJsonIndent) << "\n";
    } else {
      err << "plan: " << memory_message << "; search stopped\n";
      print_statistics(r, err);
    }
    return static_cast<int>(ExitCode::ResourceLimit);
  }
  if (o.json) {
    const std::string text = to_json(r).dump(kJsonIndent);
    out << (o.reproducible ? strip_measurements(text, kJsonIndent) : text) << "\n";
  } else {
    for (const std::string& w : r.warnings) err << "warning: " << w << "\n";
    out << format_ipc_plan(r);
    print_statistics(r, err);
  }
  return static_cast<int>(exit_code_for(r.status));
}

int run_plan(const PlanCommandOptions& o, std::ostream& out, std::ostream& err) {
  if (o.domain.empty() || o.problem.empty()) {
    throw UsageError("plan: expected DOMAIN and PROBLEM files");
  }
  if (o.time_limit < 0) throw UsageError("plan: --time-limit must not be negative");
  if (o.node_limit < 0) throw UsageError("plan: --node-limit must not be negative");
  PlannerOptions check;
  parse_search_algorithm(o.search.empty() ? kDefaultSearch : o.search,
                         check);  // reject a bad flag before reading files
  std::vector<Warning> warnings;
  const Domain domain = parse_domain_file(o.domain, warnings);
  const Problem problem = parse_problem_file(o.problem, domain, warnings);
  return run_plan_task(domain, problem, warnings, o, out, err);
}

void add_plan_command(CLI::App& app, CommandContext& ctx) {
  auto opts = std::make_shared<PlanCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "plan",
      "Solve a PDDL/M task: plan (IPC format) on stdout, statistics on stderr; exit 0 solved, "
      "1 unsolvable, 2 time-out, 3 node or memory limit");
  sub->add_option("domain", opts->domain, "PDDL/M domain file");
  sub->add_option("problem", opts->problem, "PDDL/M problem file");
  sub->add_option(
      "--search", opts->search,
      "portfolio (default for DOMAIN PROBLEM: lazy greedy alternating FF and goal "
      "count; when it stalls it restarts without preferred operators, or as an eager greedy "
      "search on tasks with varied action costs or many dead ends: docs/pddl.md), "
      "lazy-gbfs (lazy greedy, FF + "
      "preferred operators; default for --scene), gbfs (eager greedy) or wastar:W "
      "(weighted A*, weight W); the last three take (ff,goalcount) to add the goal "
      "count, e.g. 'gbfs(ff,goalcount)'");
  sub->add_option("--restart-after", opts->restart_after,
                  "DOMAIN PROBLEM: expansions after which the portfolio's first search gives up "
                  "and restarts (0: never; default 20000); it also restarts earlier when it "
                  "stalls, see --restart-stall")
      ->check([](const std::string& v) {
        return v.empty() || v[0] == '-' ? "must be a number of expansions >= 0, got " + v
                                        : std::string();
      });
  sub->add_option("--restart-stall", opts->restart_stall,
                  "DOMAIN PROBLEM: the portfolio's first search also restarts after this many "
                  "expansions in a row without a better FF value (0: only --restart-after "
                  "counts; default " +
                      std::to_string(symbolic::kDefaultRestartStallExpansions) + ")")
      ->check(non_negative_number());
  // Checked here, not in run_plan: --scene/--problem mode takes the same flags, and a negative
  // or NaN limit there was silently taken for "no limit".
  sub->add_option("--time-limit", opts->time_limit, "Seconds for grounding and search (0: none)")
      ->check(non_negative_number());
  sub->add_option("--node-limit", opts->node_limit, "Maximum expansions (0: none)")
      ->check(non_negative_number());
  sub->add_option("--module-path", opts->module_path,
                  "Folder searched for module libraries (repeatable; after the domain's folder, "
                  "before ATTACHE_MODULE_PATH)");
  sub->add_flag("--no-module-cache", opts->no_module_cache,
                "Call modules every time instead of memoizing their results");
  sub->add_flag("--json", opts->json, "Print one JSON object (plan and statistics) on stdout");
  sub->add_option("--memory-limit", opts->memory_limit_mb,
                  "Stop with exit 3 when the process's resident memory exceeds MB (0: none)")
      ->check(non_negative_number());
  sub->add_flag("--reproducible", opts->reproducible,
                "Leave measured times and memory out of --json and --out, so the same inputs and "
                "seed give byte-identical output");
  // Integrated mode (--scene / --problem): planner/integrated, app/commands/plan_scene_mode.h.
  auto scene = std::make_shared<ScenePlanOptions>();
  add_scene_plan_options(*sub, *scene);
  sub->callback([opts, scene, &ctx] {
    if (scene_plan_requested(*scene)) {
      if (!opts->domain.empty() || !opts->problem.empty())
        throw UsageError("plan: DOMAIN PROBLEM and --scene/--problem exclude each other");
      scene->memory_limit_mb = opts->memory_limit_mb;
      scene->reproducible = opts->reproducible;
      ctx.exit_code = run_scene_plan(*scene, opts->search.empty() ? "lazy-gbfs" : opts->search,
                                     opts->time_limit, opts->node_limit, opts->module_path,
                                     opts->json, ctx.out, ctx.err);
      return;
    }
    ctx.exit_code = run_plan(*opts, ctx.out, ctx.err);
  });
}

}  // namespace attache::cli
