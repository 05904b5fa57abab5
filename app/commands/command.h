#pragma once
// Subcommand registration for attache-cli. Each subcommand lives in its own file pair and adds
// itself to the CLI11 app; its callback stores the exit code in the context.

#include <CLI/CLI.hpp>
#include <iosfwd>

namespace attache::cli {

struct CommandContext {
  std::ostream& out;
  std::ostream& err;
  int exit_code = 0;
};

void add_scene_info_command(CLI::App& app, CommandContext& ctx);
void add_problem_command(CLI::App& app, CommandContext& ctx);
void add_render_command(CLI::App& app, CommandContext& ctx);
void add_move_command(CLI::App& app, CommandContext& ctx);
void add_distance_command(CLI::App& app, CommandContext& ctx);
void add_validate_command(CLI::App& app, CommandContext& ctx);
void add_plan_command(CLI::App& app, CommandContext& ctx);
void add_default_command(CLI::App& app, CommandContext& ctx);
void add_batch_command(CLI::App& app, CommandContext& ctx);

}  // namespace attache::cli
