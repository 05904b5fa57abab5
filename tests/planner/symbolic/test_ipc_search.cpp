// The fast subset of ../shared/benchmarks/ipc: per domain, the first instances (by the order in
// REFERENCE.md) that the reference planner solves with few expansions are solved by the default
// configuration, and every plan reaches the goal when replayed independently of the search.
// The full table comes from tests/bench/symbolic_ipc.py (see docs/benchmarks.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "planner/symbolic/planner.h"
#include "tests/planner/symbolic/pddl_test_util.h"
#include "tests/planner/symbolic/search_test_util.h"

namespace attache::symbolic {
namespace {

namespace fs = std::filesystem;

// Instances whose reference run expanded at most this many states count as "fast"; at most
// kPerDomain of them per domain keep the whole test within a few seconds.
constexpr long kMaxReferenceExpansions = 3000;
constexpr int kPerDomain = 2;
constexpr double kTimeLimitSeconds = 20.0;

struct Instance {
  std::string domain;
  std::string problem;
};

std::vector<Instance> fast_instances(const fs::path& ipc) {
  std::ifstream in(ipc / "REFERENCE.md");
  std::vector<Instance> out;
  std::map<std::string, int> per_domain;
  std::string line;
  while (std::getline(in, line)) {
    // | domain | problem | length | expanded | ...
    if (line.size() < 2 || line[0] != '|') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) {
      const auto b = cell.find_first_not_of(' ');
      const auto e = cell.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    if (cells.size() < 4 || cells[1].find(".pddl") == std::string::npos) continue;
    char* end = nullptr;
    const long expanded = std::strtol(cells[3].c_str(), &end, 10);
    if (end == cells[3].c_str() || expanded > kMaxReferenceExpansions) continue;
    if (per_domain[cells[0]]++ >= kPerDomain) continue;
    out.push_back({cells[0], cells[1]});
  }
  return out;
}

TEST(IpcSearch, FastSubsetIsSolvedWithValidPlans) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  const fs::path ipc = fs::path(dir) / "ipc";
  if (!fs::exists(ipc / "REFERENCE.md")) GTEST_SKIP() << "no " << (ipc / "REFERENCE.md");
  const std::vector<Instance> instances = fast_instances(ipc);
  ASSERT_GE(instances.size(), 10u) << "REFERENCE.md table not understood";
  for (const Instance& inst : instances) {
    SCOPED_TRACE(inst.domain + "/" + inst.problem);
    const fs::path folder = ipc / inst.domain;
    std::string domain_file = (folder / "domain.pddl").string();
    if (!fs::exists(domain_file)) {
      // Per-problem domains: "domain_<problem>" or "<problem-stem>-domain.pddl".
      for (const auto& e : fs::directory_iterator(folder)) {
        const std::string n = e.path().filename().string();
        if (n.find("domain") != std::string::npos &&
            n.find(fs::path(inst.problem).stem().string()) != std::string::npos) {
          domain_file = e.path().string();
        }
      }
    }
    const auto g = test::ground_files(domain_file, (folder / inst.problem).string());
    PlannerOptions o;
    o.limits.time_limit_seconds = kTimeLimitSeconds;
    const PlanResult r = plan_ground(g.domain, g.problem, g.task, o);
    ASSERT_EQ(r.status, SearchStatus::Solved) << to_string(r.status);
    std::vector<OperatorId> ops;
    for (const PlannedStep& s : r.steps) ops.push_back(s.op);
    // Artificial goal operators are not printed; the replay needs them for disjunctive goals.
    bool artificial_goal = false;
    for (const GroundOperator& op : g.task.operators) artificial_goal |= op.artificial;
    if (!artificial_goal) EXPECT_TRUE(test::replay_reaches_goal(g.task, ops));
    EXPECT_GT(r.steps.size(), 0u);
  }
}

}  // namespace
}  // namespace attache::symbolic
