#pragma once
// Batches of integrated planning runs (Tables I and II): every run is an independent child
// process `attache-cli plan --problem P [--scene S] --seed N --json` (deterministic seed, one
// JSON result), J at a time; results are aggregated per (problem, scene) and printed as
// Markdown beside the paper's figures (scenes/paper_results.yaml), CSV or JSON.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace attache::integrated {

struct BatchOptions {
  std::vector<std::string> problems;
  std::vector<std::string> scenes;  ///< each problem runs against each; empty: the problem's own
  int runs = 10;
  std::uint64_t seed = 1;  ///< run i gets seed + i
  int jobs = 1;
  double time_limit_seconds = 60;
  unsigned threads = 1;                 ///< roadmap threads per run (one core per run by default)
  std::string executable;               ///< attache-cli to run; empty: this process's executable
  std::vector<std::string> extra_args;  ///< passed to every run (e.g. --search)
};

/// One child run.
struct RunResult {
  std::string problem, scene;  ///< as given
  std::uint64_t seed = 0;
  int exit_code = -1;
  bool solved = false, valid = false;
  double seconds = 0;      ///< the planner's total (validation included), wall clock
  double cpu_seconds = 0;  ///< the child's user + system CPU time (what the run costs on a core)
  double search_seconds = 0, geometry_seconds = 0;
  int plan_length = 0;
  long module_calls = 0;  ///< every module call of the search, relaxed questions included
  long relaxed_calls = 0, geometric_checks = 0, failed_checks = 0;
  double peak_mb = 0;  ///< child's max RSS
  std::string error;   ///< stderr tail when the run failed
};

/// Aggregate of one (problem, scene).
struct BatchRow {
  std::string problem, scene;
  std::string key;        ///< problem file stem, e.g. "class1-01"
  std::string scene_key;  ///< scene file stem, e.g. "dexterity_board"
  int runs = 0, solved = 0, valid = 0, invalid = 0;
  double mean = 0, stddev = 0, median = 0, max = 0;  ///< wall clock [s]
  double cpu_mean = 0, cpu_median = 0, cpu_max = 0;  ///< child CPU time [s]
  double plan_length = 0, module_calls = 0, relaxed_calls = 0, geometric_checks = 0,
         failed_checks = 0;
  double peak_mb = 0;  ///< max over runs
  std::string first_error;
};

/// Runs every (problem, scene, seed) and returns the raw results in a stable order.
std::vector<RunResult> run_batch(const BatchOptions& options);

std::vector<BatchRow> aggregate(const std::vector<RunResult>& runs);

/// Paper figures: key → scene column ("" for Table I, "without"/"with" for Table II) →
/// {mean, std}. Missing file or keys: empty.
using PaperFigures = std::map<std::string, std::map<std::string, std::pair<double, double>>>;
PaperFigures load_paper_figures(const std::string& path);

std::string format_markdown(const std::vector<BatchRow>& rows, const PaperFigures& paper);
std::string format_csv(const std::vector<BatchRow>& rows);
std::string format_json(const std::vector<BatchRow>& rows, const std::vector<RunResult>& runs);

}  // namespace attache::integrated
