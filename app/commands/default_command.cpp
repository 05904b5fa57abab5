#include "app/commands/default_command.h"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/commands/option_checks.h"
#include "app/commands/scene_info_command.h"
#include "core/error.h"
#include "core/scene_loader.h"
#include "planner/integrated/integrated_planner.h"
#include "planner/modules/data_paths.h"

namespace attache::cli {
namespace {

constexpr int kJsonIndent = 2;

/// A scene the user names is taken as given (relative to the working directory), so a typo is
/// reported as such; only the bundled default is looked up in the data root.
std::string scene_path(const DefaultJobOptions& options) {
  if (!options.scene.empty()) return options.scene;
  return manipulation::resolve_data_path(kDefaultScene);
}

}  // namespace

void run_default_job(const DefaultJobOptions& options, CommandContext& ctx) {
  const std::string path = scene_path(options);
  const Scene scene = load_scene(path);
  // Stage 2 (planner/integrated): plan the scene's default goal, validated, and print the plan.
  integrated::IntegratedResult plan;
  const bool has_goal = !scene.options.default_goal.empty();
  if (has_goal) {
    integrated::IntegratedOptions planning;
    planning.time_limit_seconds = options.time_limit_seconds;
    plan = integrated::plan_scene_goal(path, scene.options.default_goal, planning);
  }
  if (options.json) {
    nlohmann::ordered_json j;
    j["job"] = has_goal ? "plan-default-goal" : "scene-summary";
    j["summary"] = scene_summary_json(scene);
    if (has_goal) {
      j["goal"] = scene.options.default_goal;
      j["result"] = nlohmann::json::parse(integrated::plan_json(plan, -1, false));
    }
    ctx.out << j.dump(kJsonIndent) << "\n";
  } else {
    ctx.out << "attache: headless main job (no display) on the default scene\n\n";
    print_scene_summary(scene, ctx.out);
    if (has_goal) {
      ctx.out << "\ngoal: " << scene.options.default_goal << "\n";
      if (plan.solved) {
        ctx.out << "plan (" << plan.plan.size() << " steps, "
                << (plan.valid ? "valid: symbolic and geometric (FCL) checks passed"
                               : "INVALID: " + plan.invalid_reason)
                << "):\n"
                << integrated::ipc_plan_text(plan);
      } else {
        ctx.out << "no plan: " << symbolic::to_string(plan.status) << "\n";
      }
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "planning %.2f s (search %.2f s, geometry %.2f s), validation %.2f s, "
                    "%ld geometric checks, peak %.1f MB\n",
                    plan.stats.planning_seconds, plan.stats.search_seconds,
                    plan.stats.geometry_seconds, plan.stats.validation_seconds,
                    plan.stats.geometric_checks, plan.stats.peak_memory_bytes / (1024.0 * 1024.0));
      ctx.out << buf;
    }
  }
  ctx.exit_code = static_cast<int>(!has_goal || (plan.solved && plan.valid) ? ExitCode::Success
                                   : plan.solved                            ? ExitCode::Invalid
                                                                            : ExitCode::NoSolution);
}

void add_default_command(CLI::App& app, CommandContext& ctx) {
  auto opts = std::make_shared<DefaultJobOptions>();
  CLI::App* sub = app.add_subcommand(
      "default", "The main job without a display: summarise the bundled default scene (" +
                     std::string(kDefaultScene) + ") and plan its default goal");
  sub->add_option("--scene", opts->scene, "Use this scene file instead of the bundled default");
  sub->add_flag("--json", opts->json, "Print one JSON object instead of text");
  sub->add_option("--time-limit", opts->time_limit_seconds, "Planning time limit [s]")
      ->check(positive_number());
  sub->callback([opts, &ctx] { run_default_job(*opts, ctx); });
}

}  // namespace attache::cli
