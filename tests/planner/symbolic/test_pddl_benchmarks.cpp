// Every IPC and TFD/M benchmark in ../shared/benchmarks parses unchanged; the TFD/M quirks come
// out as the documented warnings and nothing else.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "planner/symbolic/pddl_parser.h"
#include "tests/planner/symbolic/pddl_test_util.h"

namespace attache::symbolic {
namespace {

namespace fs = std::filesystem;

struct Folder {
  fs::path domain;
  std::vector<fs::path> problems;
};

Folder scan(const fs::path& dir) {
  Folder f;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".pddl") continue;
    if (e.path().filename().string().find("domain") != std::string::npos) {
      f.domain = e.path();
    } else {
      f.problems.push_back(e.path());
    }
  }
  std::sort(f.problems.begin(), f.problems.end());
  return f;
}

/// Parses a folder; returns the number of problems; all warnings go to `warnings`.
int parse_folder(const fs::path& dir, std::vector<Warning>& warnings, Domain* out = nullptr) {
  const Folder f = scan(dir);
  EXPECT_FALSE(f.domain.empty()) << dir;
  EXPECT_FALSE(f.problems.empty()) << dir;
  Domain d;
  try {
    d = parse_domain_file(f.domain.string(), warnings);
  } catch (const Error& e) {
    ADD_FAILURE() << e.what();
    return 0;
  }
  int n = 0;
  for (const fs::path& p : f.problems) {
    try {
      const Problem problem = parse_problem_file(p.string(), d, warnings);
      EXPECT_GT(problem.objects.size(), 0u) << p;
      ++n;
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
  if (out) *out = std::move(d);
  return n;
}

TEST(PddlBenchmarks, EveryIpcDomainAndProblemParsesWithoutWarnings) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  int problems = 0;
  int folders = 0;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "ipc")) {
    if (!e.is_directory()) continue;
    std::vector<Warning> w;
    problems += parse_folder(e.path(), w);
    ++folders;
    for (const Warning& x : w) ADD_FAILURE() << "unexpected warning: " << x.str();
  }
  EXPECT_EQ(folders, 13);
  EXPECT_EQ(problems, 145);  // REFERENCE.md: 145 instances
}

bool has_warning(const std::vector<Warning>& w, const std::string& text) {
  return std::any_of(w.begin(), w.end(),
                     [&](const Warning& x) { return x.message.find(text) != std::string::npos; });
}

TEST(PddlBenchmarks, TfdModularParsesWithOnlyTheDocumentedQuirks) {
  ATTACHE_REQUIRE_BENCHMARKS(dir);
  const fs::path root = fs::path(dir) / "tfd-modular";

  std::vector<Warning> w;
  Domain d;
  EXPECT_EQ(parse_folder(root / "modules-test", w, &d), 31);
  ASSERT_EQ(d.modules.size(), 2u);
  EXPECT_EQ(d.modules[1].function, "countIt");
  EXPECT_EQ(d.modules[1].written.size(), 1u);
  // p00 initialises (stepped-on); every other problem leaves it to the module's "read as 0".
  EXPECT_EQ(w.size(), 30u);
  for (const Warning& x : w) {
    EXPECT_NE(x.message.find("function 'stepped-on' is never initialised"), std::string::npos)
        << x.str();
  }

  w.clear();
  EXPECT_EQ(parse_folder(root / "costtest", w, &d), 1);
  EXPECT_TRUE(w.empty());
  EXPECT_EQ(d.actions[0].duration[0].value.kind, NumericExpr::Kind::Module);

  w.clear();
  EXPECT_EQ(parse_folder(root / "transport-modules", w, &d), 30);
  EXPECT_TRUE(has_warning(w, "function 'fuel-demand' is not declared"));
  for (const Warning& x : w) {
    EXPECT_TRUE(x.message.find("is not declared in the domain") != std::string::npos) << x.str();
  }

  w.clear();
  EXPECT_EQ(parse_folder(root / "crewplanning-modules", w, &d), 30);
  // Only p01 initialises (effectsCalled); p02..p30 rely on "read as 0".
  ASSERT_EQ(w.size(), 2u + 29u);
  EXPECT_TRUE(has_warning(w, "type 'objects' is used as a supertype"));
  EXPECT_TRUE(has_warning(w, "type 'CrewMemeber' is not declared"));
  for (std::size_t i = 2; i < w.size(); ++i) {
    EXPECT_NE(w[i].message.find("function 'effectscalled' is never initialised"), std::string::npos)
        << w[i].str();
  }
}

}  // namespace
}  // namespace attache::symbolic
