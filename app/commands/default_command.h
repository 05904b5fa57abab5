#pragma once
// `attache-cli default [--scene FILE] [--json]`: the main job `bash setup.sh run` performs when
// there is no display. Today it loads the bundled default scene (scenes/tables.yaml) and prints
// its summary; the integrated planner extends it to plan the scene's default goal.

#include <string>

#include "app/commands/command.h"

namespace attache::cli {

/// The bundled scene the main job uses, relative to the data root (ATTACHE_DATA_DIR, else the
/// source tree the program was built from).
inline constexpr const char* kDefaultScene = "scenes/tables.yaml";

inline constexpr double kDefaultJobTimeLimitSeconds = 60.0;

struct DefaultJobOptions {
  std::string scene;  ///< scene file; empty = kDefaultScene from the data root
  bool json = false;  ///< one JSON object instead of text
  /// Planning time limit [s]; the main job must end even on a scene whose goal is hard.
  double time_limit_seconds = kDefaultJobTimeLimitSeconds;
};

/// Runs the main job: resolves and loads the scene, then reports on it on ctx.out. Each stage
/// of the job is a step in this function, so planning slots in after the summary. Throws
/// attache::Error (FileNotFoundError, ParseError, ...) for bad input; sets ctx.exit_code.
void run_default_job(const DefaultJobOptions& options, CommandContext& ctx);

}  // namespace attache::cli
