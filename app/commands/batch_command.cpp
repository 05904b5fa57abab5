#include "app/commands/batch_command.h"

#include <memory>

#include "app/commands/option_checks.h"
#include "core/error.h"
#include "core/output_file.h"
#include "planner/integrated/batch_runner.h"
#include "planner/modules/data_paths.h"

namespace attache::cli {

void add_batch_command(CLI::App& app, CommandContext& ctx) {
  struct Options {
    integrated::BatchOptions batch;
    std::string format = "md";
    std::string paper;
    std::string out;
    std::string search;
    bool informed = true;
    std::string memory_limit;  ///< passed to every run as plan --memory-limit
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "batch", "Repeat integrated planning runs and tabulate them beside the paper (Tables I, II)");
  sub->add_option("problems", o->batch.problems, "Manipulation problem files")->required();
  sub->add_option("--runs", o->batch.runs, "Runs per problem and scene (seeds S, S+1, ...)")
      ->check(positive_number());
  sub->add_option("--seed", o->batch.seed, "First seed");
  sub->add_option("--jobs", o->batch.jobs, "Runs at a time")->check(positive_number());
  sub->add_option("--scene", o->batch.scenes,
                  "Run every problem against this scene (repeatable: one column each)");
  sub->add_option("--time-limit", o->batch.time_limit_seconds, "Seconds per run (0: none)")
      ->check(non_negative_number());
  sub->add_option("--threads", o->batch.threads, "Roadmap threads per run")
      ->check(non_negative_number());
  sub->add_option("--search", o->search, "Search configuration passed to every run");
  sub->add_flag("--informed,!--no-informed", o->informed,
                "Every run with geometric knowledge in the heuristic (default; --no-informed: "
                "without)");
  sub->add_option("--memory-limit", o->memory_limit,
                  "Resident memory limit per run [MB]; a run over it stops with exit 3 (0: none)")
      ->check(non_negative_number());
  sub->add_option("--format", o->format, "md (default), csv or json")
      ->check(CLI::IsMember({"md", "csv", "json"}));
  sub->add_option("--paper", o->paper,
                  "Paper figures (default: scenes/paper_results.yaml from the data root)");
  sub->add_option("--out", o->out, "Write the table to FILE instead of stdout");
  sub->callback([o, &ctx] {
    if (!o->search.empty()) o->batch.extra_args = {"--search", o->search};
    o->batch.extra_args.push_back(o->informed ? "--informed" : "--no-informed");
    if (!o->memory_limit.empty())
      o->batch.extra_args.insert(o->batch.extra_args.end(), {"--memory-limit", o->memory_limit});
    // Runs take minutes: find an unusable --out before them, not after.
    if (!o->out.empty()) check_output_writable(o->out);
    const auto runs = integrated::run_batch(o->batch);
    const auto rows = integrated::aggregate(runs);
    std::string text;
    if (o->format == "csv") {
      text = integrated::format_csv(rows);
    } else if (o->format == "json") {
      text = integrated::format_json(rows, runs) + "\n";
    } else {
      const std::string paper = o->paper.empty()
                                    ? manipulation::resolve_data_path("scenes/paper_results.yaml")
                                    : o->paper;
      text = integrated::format_markdown(rows, integrated::load_paper_figures(paper));
    }
    if (o->out.empty()) {
      ctx.out << text;
    } else {
      write_file_atomically(o->out, text);
    }
    bool all = true;
    for (const auto& r : rows) all = all && r.valid == r.runs;
    ctx.exit_code = static_cast<int>(all ? ExitCode::Success : ExitCode::NoSolution);
  });
}

}  // namespace attache::cli
