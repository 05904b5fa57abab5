#include "app/cli.h"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "app/commands/command.h"
#include "core/error.h"

namespace attache::cli {

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"attache-cli: headless task and motion planning (Attaché)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "attache 0.1.0");
  CommandContext ctx{out, err};
  add_scene_info_command(app, ctx);
  add_problem_command(app, ctx);
  add_render_command(app, ctx);
  add_move_command(app, ctx);
  add_distance_command(app, ctx);
  add_validate_command(app, ctx);
  add_plan_command(app, ctx);
  add_default_command(app, ctx);
  add_batch_command(app, ctx);
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      out << app.help();
      return 0;
    } catch (const CLI::CallForAllHelp&) {
      out << app.help("", CLI::AppFormatMode::All);
      return 0;
    } catch (const CLI::CallForVersion&) {
      out << app.version() << "\n";
      return 0;
    } catch (const CLI::ParseError& e) {
      // Subcommand help (`attache-cli scene-info --help`) also arrives here with exit code 0.
      if (e.get_exit_code() == 0) {
        out << (app.get_subcommands().empty() ? app.help() : app.get_subcommands().front()->help());
        return 0;
      }
      // A rejected flag value names the subcommand, like the commands' own usage errors
      // ("problem: --budget: must not be negative (got -1)").
      const bool flag_value = dynamic_cast<const CLI::ValidationError*>(&e) != nullptr;
      const auto& subs = app.get_subcommands();
      err << (flag_value && !subs.empty() ? subs.front()->get_name() : "attache-cli") << ": "
          << e.what() << "\nRun with --help for usage.\n";
      return static_cast<int>(ExitCode::Usage);
    }
    return ctx.exit_code;
  } catch (const Error& e) {
    err << e.what() << "\n";
    return static_cast<int>(e.code());
  } catch (const std::bad_alloc&) {
    err << "attache-cli: out of memory\n";
    return static_cast<int>(ExitCode::ResourceLimit);
  } catch (const std::exception& e) {
    err << "attache-cli: internal error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::Internal);
  }
}

}  // namespace attache::cli
