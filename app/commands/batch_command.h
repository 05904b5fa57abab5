#pragma once
// `attache-cli batch PROBLEM... [--runs 10] [--seed S] [--jobs J] [--format md|csv|json]
//  [--scene SCENE]... [--time-limit S] [--threads N] [--paper FILE] [--out FILE]`
// Repeats integrated planning runs (planner/integrated/batch_runner.h), each an independent child
// process with its own seed, and prints per problem (and scene) success, mean ± std, median and
// max runtime, plan length, module calls and peak memory; Markdown puts the paper's figures
// (scenes/paper_results.yaml) beside ours. Exit code 0 when every run was solved and valid,
// 1 otherwise; 64–73 for bad input.

#include "app/commands/command.h"

namespace attache::cli {
void add_batch_command(CLI::App& app, CommandContext& ctx);
}
