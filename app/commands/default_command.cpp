#include "app/commands/default_command.h"

#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/commands/scene_info_command.h"
#include "core/error.h"
#include "core/scene_loader.h"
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
  if (options.json) {
    nlohmann::ordered_json j;
    j["job"] = "scene-summary";
    j["summary"] = scene_summary_json(scene);
    ctx.out << j.dump(kJsonIndent) << "\n";
  } else {
    ctx.out << "attache: headless main job (no display) on the default scene\n\n";
    print_scene_summary(scene, ctx.out);
  }
  ctx.exit_code = static_cast<int>(ExitCode::Success);
}

void add_default_command(CLI::App& app, CommandContext& ctx) {
  auto opts = std::make_shared<DefaultJobOptions>();
  CLI::App* sub = app.add_subcommand(
      "default", "The main job without a display: summarise the bundled default scene (" +
                     std::string(kDefaultScene) + ")");
  sub->add_option("--scene", opts->scene, "Use this scene file instead of the bundled default");
  sub->add_flag("--json", opts->json, "Print one JSON object instead of text");
  sub->callback([opts, &ctx] { run_default_job(*opts, ctx); });
}

}  // namespace attache::cli
