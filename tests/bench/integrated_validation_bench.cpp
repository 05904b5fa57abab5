// The dense FCL validation of integrated plans, timed on its own (CPU per check, samples, FCL
// queries), so a change to GeometricValidator is measured on the same trajectories each time:
//
//   integrated_validation_bench [--repeat N] [--seed S] PROBLEM.pddl...
//
// Each problem is planned once (validation off), then the plan is checked N times; one line per
// problem: CPU of the validator's construction and first check, CPU median of the checks, samples,
// FCL distance queries, AABB skips, min clearance.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "core/scene_loader.h"
#include "planner/integrated/geometric_validator.h"
#include "planner/integrated/integrated_planner.h"

namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace attache;
  int repeat = 5;
  std::uint64_t seed = 1;
  std::vector<std::string> problems;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else {
      problems.push_back(a);
    }
  }
  if (problems.empty()) {
    std::fprintf(stderr, "usage: %s [--repeat N] [--seed S] PROBLEM.pddl...\n", argv[0]);
    return 2;
  }
  std::printf(
      "| problem | steps | CPU: validator + first check [s] | CPU: check median [s] | samples | "
      "FCL queries | AABB skips "
      "| "
      "min clearance [mm] | valid |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& p : problems) {
    integrated::IntegratedOptions o;
    o.seed = seed;
    o.threads = 1;
    o.validate = false;
    const integrated::IntegratedResult r = integrated::plan_problem_file(p, o);
    if (!r.solved) {
      std::printf("| %s | unsolved | | | | | | | |\n", p.c_str());
      continue;
    }
    auto scene = std::make_shared<Scene>(load_scene(r.scene_file));
    // What a plan's validation costs: the validator and its first check, which builds the FCL
    // hierarchies of the bodies it comes near; the repeats time the check alone.
    const double c_build = cpu_seconds();
    const integrated::GeometricValidator validator(scene);
    integrated::GeometricValidation v = validator.validate(r.geometry);
    const double first_seconds = cpu_seconds() - c_build;
    std::vector<double> cpu;
    for (int k = 0; k < repeat; ++k) {
      const double c0 = cpu_seconds();
      v = validator.validate(r.geometry);
      cpu.push_back(cpu_seconds() - c0);
    }
    std::sort(cpu.begin(), cpu.end());
    char clearance[32];
    const bool exact = v.min_clearance < v.clearance_range_end;
    std::snprintf(clearance, sizeof clearance, "%s%.1f", exact ? "" : "> ",
                  (exact ? v.min_clearance : v.clearance_range_end) * 1e3);
    std::printf("| %s | %zu | %.3f | %.3f | %ld | %ld | %ld | %s | %s |\n", p.c_str(),
                r.geometry.steps.size(), first_seconds, cpu[cpu.size() / 2], v.samples,
                v.pair_distances, v.pair_aabb_skips, clearance,
                v.valid ? "yes" : ("NO: " + v.reason).c_str());
    std::fflush(stdout);
  }
  return 0;
}
