// symbolic-plan-bench DOMAIN PROBLEM [--search X] [--time-limit S] [--restart-after N]
// [--validate] [--progress]: one planner run
// (planner/symbolic/planner.h) printed as one JSON line for tests/bench/symbolic_ipc.py — the same
// library calls `attache-cli plan` makes, without the GUI/geometry libraries' start-up. With
// --validate the plan is re-read and checked by the independent validator in the same process.
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/error.h"
#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/plan_reader.h"
#include "planner/symbolic/plan_validator.h"
#include "planner/symbolic/planner.h"

int main(int argc, char** argv) {
  using namespace attache;
  using namespace attache::symbolic;
  if (argc < 3) {
    std::cerr << "usage: symbolic-plan-bench DOMAIN PROBLEM [--search X] [--time-limit S] "
                 "[--restart-after N] [--validate] [--progress]\n";
    return static_cast<int>(ExitCode::Usage);
  }
  PlannerOptions o;
  bool validate = false;
  try {
    parse_search_algorithm("portfolio", o);  // what `attache-cli plan` runs without --search
    for (int i = 3; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--search" && i + 1 < argc) {
        parse_search_algorithm(argv[++i], o);
      } else if (a == "--time-limit" && i + 1 < argc) {
        o.limits.time_limit_seconds = std::atof(argv[++i]);
      } else if (a == "--restart-after" && i + 1 < argc) {
        o.restart_after_expansions = std::atol(argv[++i]);
      } else if (a == "--validate") {
        validate = true;
      } else if (a == "--progress") {
        // Where a search stalls: every new best FF value (and about once a second) on stderr.
        o.limits.progress = [](const SearchProgress& p) {
          std::cerr << "progress: expanded " << p.expanded << " evaluated " << p.evaluated
                    << " best_h " << p.best_h << " t " << p.elapsed_seconds << "\n";
        };
      } else {
        throw UsageError("unknown argument '" + a + "'");
      }
    }
    std::vector<Warning> warnings;
    const Domain d = parse_domain_file(argv[1], warnings);
    const Problem p = parse_problem_file(argv[2], d, warnings);
    const PlanResult r = plan(d, p, o);
    nlohmann::json j{{"status", to_string(r.status)},
                     {"length", r.steps.size()},
                     {"cost", r.cost},
                     {"expanded", r.search.expanded},
                     {"algorithm", r.algorithm},
                     {"restarts", r.search.restarts},
                     {"evaluated", r.search.evaluated},
                     {"grounding_seconds", r.grounding_seconds},
                     {"search_seconds", r.search_seconds},
                     {"total_seconds", r.total_seconds},
                     {"peak_memory_bytes", r.peak_memory_bytes}};
    if (validate && r.status == SearchStatus::Solved) {
      const Plan plan = read_plan(format_ipc_plan(r), "<plan>", d, p);
      // The validator calls modules itself (its own runtime, as `attache-cli validate` does).
      std::unique_ptr<ModuleRuntime> runtime;
      if (!d.modules.empty()) {
        runtime = std::make_unique<ModuleRuntime>(d, p, o.module_path);
        runtime->init();
      }
      PlanValidator validator(d, p, runtime.get());
      const ValidationResult v = validator.validate(plan);
      j["valid"] = v.valid;
      if (!v.valid) j["validation"] = v.reason;
    }
    std::cout << j.dump() << "\n";
    return r.status == SearchStatus::Solved ? 0 : 1;
  } catch (const Error& e) {
    std::cerr << e.what() << "\n";
    return static_cast<int>(e.code());
  }
}
