// attache-cli plan DOMAIN PROBLEM through the CLI: the IPC plan on stdout feeds `validate`,
// statistics go to stderr, --json is one object, every --search configuration solves, and each
// outcome and kind of bad input has its README exit code and message.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "tests/app/cli_runner.h"
#include "tests/test_data.h"

namespace attache {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::run_cli;

std::string gripper_problem(int balls, const std::string& goal_override = "") {
  std::string objs, init, goal;
  for (int i = 1; i <= balls; ++i) {
    const std::string b = "b" + std::to_string(i);
    objs += " " + b;
    init += " (at " + b + " rooma)";
    goal += " (at " + b + " roomb)";
  }
  return "(define (problem g) (:domain gripper) (:objects rooma roomb - room" + objs +
         " - ball left right - gripper) (:init (at-robby rooma) (free left) (free right)" + init +
         ") (:goal " + (goal_override.empty() ? "(and" + goal + ")" : goal_override) + "))";
}

// The paper's manipulation domain (section II) with its pick-up excerpt as printed: the grasp
// parameter is declared `?q - grasp` but used as `?g`.
const char* const kPaperExcerpt = R"((define (domain manipulation)
  (:requirements :typing :durative-actions :numeric-fluents :modules)
  (:types movable static grasp - object)
  (:predicates (arm_moving) (on ?x - movable ?y - static) (handempty)
               (holding ?x - movable ?g - grasp))
  (:modules
   (checkTransit ?target - movable ?place - static ?grasp - grasp
     conditionchecker checkTransit@libTraj.so))
  (:durative-action pick-up
   :parameters (?x - movable ?y - static ?q - grasp)
   :duration (= ?duration 1)
   :condition (and
      (at start (not (arm_moving)))
      (at start (on ?x ?y))
      (at start (handempty))
      (at start ([checkTransit ?x ?y ?g])))
   :effect (and (at start (arm_moving)) (at end (not (arm_moving)))
                (at end (not (on ?x ?y))) (at end (holding ?x ?g)))))
)";

class PlanCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "attache-plan-XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
    domain_ = write("domain.pddl", test::gripper_domain());
    problem_ = write("problem.pddl", gripper_problem(4));
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  /// Validates `plan_text` with `attache-cli validate` (from a file, as a pipe would).
  CliResult validate(const std::string& plan_text) {
    return run_cli({"validate", domain_, problem_, write("plan.txt", plan_text)});
  }
  std::string dir_, domain_, problem_;
};

/// Number of lines of `text` matching the IPC plan format; -1 if any line does not.
int ipc_steps(const std::string& text) {
  static const std::regex kStep(R"(\d+\.\d{3}: \([a-z0-9_-]+( [a-z0-9_-]+)*\) \[\d+\.\d{3}\])");
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (!std::regex_match(line, kStep)) return -1;
    ++n;
  }
  return n;
}

TEST_F(PlanCommand, IpcPlanOnStdoutIsAcceptedByValidate) {
  const CliResult r = run_cli({"plan", domain_, problem_});
  ASSERT_EQ(r.code, 0) << r.err;
  // 4 balls, 2 grippers: 2 round trips of pick, pick, move, drop, drop (+ a move back).
  EXPECT_GE(ipc_steps(r.out), 11) << r.out;
  EXPECT_NE(r.err.find("status: solved"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" expanded, "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("peak memory"), std::string::npos) << r.err;
  const CliResult v = validate(r.out);
  EXPECT_EQ(v.code, 0) << v.out << v.err;
  EXPECT_EQ(v.out.rfind("Plan valid: " + std::to_string(ipc_steps(r.out)) + " steps", 0), 0u)
      << v.out;
}

TEST_F(PlanCommand, ValidateRejectsATamperedPlan) {
  const CliResult r = run_cli({"plan", domain_, problem_});
  ASSERT_EQ(r.code, 0) << r.err;
  // Dropping the last step leaves one ball short of room b.
  std::string cut = r.out.substr(0, r.out.rfind('\n', r.out.size() - 2) + 1);
  const CliResult v = validate(cut);
  EXPECT_EQ(v.code, static_cast<int>(ExitCode::Invalid)) << v.out;
  EXPECT_NE(v.out.find("the goal is not reached"), std::string::npos) << v.out;
}

TEST_F(PlanCommand, JsonIsOneObjectWithPlanAndStatistics) {
  const CliResult r = run_cli({"plan", domain_, problem_, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);  // throws on anything but one object
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.at("status"), "solved");
  EXPECT_EQ(j.at("algorithm"), "lazy-gbfs(ff,goalcount)");
  const std::string plan = j.at("plan_text");
  EXPECT_EQ(ipc_steps(plan), j.at("length").get<int>());
  EXPECT_EQ(validate(plan).code, 0);
  EXPECT_GT(j.at("statistics").at("expanded").get<long>(), 0) << j.dump();
  EXPECT_GE(j.at("statistics").at("generated").get<long>(),
            j.at("statistics").at("expanded").get<long>());
  EXPECT_TRUE(j.at("grounding").contains("operators"));
  EXPECT_TRUE(j.contains("modules"));
}

TEST_F(PlanCommand, EverySearchConfigurationSolvesAndValidates) {
  const std::pair<const char*, const char*> configs[] = {
      {"portfolio", "lazy-gbfs(ff,goalcount)"},
      {"lazy-gbfs", "lazy-gbfs"},
      {"lazy-gbfs(ff,goalcount)", "lazy-gbfs(ff,goalcount)"},
      {"gbfs", "gbfs"},
      {"gbfs(ff,goalcount)", "gbfs(ff,goalcount)"},
      {"wastar:2", "wastar:2"},
      {"wastar:1", "wastar:1"},
  };
  for (const auto& [search, name] : configs) {
    SCOPED_TRACE(search);
    const CliResult r = run_cli({"plan", domain_, problem_, "--search", search, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("algorithm"), name);
    EXPECT_EQ(validate(j.at("plan_text")).code, 0);
    EXPECT_GE(j.at("length").get<int>(), 11);  // the optimal plan
  }
}

TEST_F(PlanCommand, RestartAfterRunsTheSecondSearch) {
  const CliResult r = run_cli({"plan", domain_, problem_, "--restart-after", "2", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("algorithm"), "lazy-gbfs(ff,goalcount) then lazy-gbfs(ff,goalcount,no-preferred)");
  EXPECT_EQ(j.at("statistics").at("restarts"), 1);
  // Only the plateau restart of tasks with action costs defers evaluations; this one has none.
  EXPECT_EQ(j.at("statistics").at("deferred"), 0);
  EXPECT_EQ(validate(j.at("plan_text")).code, 0);
  const CliResult text = run_cli({"plan", domain_, problem_, "--restart-after", "2"});
  EXPECT_NE(text.err.find(", 1 restart"), std::string::npos) << text.err;
}

// `plan` without --search is the documented default (docs/pddl.md, "portfolio (default)"): on a
// task whose first search stalls on a plateau (tests/data/pddl/plateau-trap) it restarts, after
// --restart-stall's default, with the plateau restart — every successor deferred, the relaxed-
// plan lookahead — and the plan validates (tests/planner/symbolic/test_plateau_restart.cpp checks
// the same run in the planner, and where the plateau restart does not run).
TEST_F(PlanCommand, DefaultSearchRestartsAPlateauStallWithTheLookahead) {
  const std::string dir = std::string(ATTACHE_TEST_DATA_DIR) + "/pddl/plateau-trap/";
  const std::string domain = dir + "domain.pddl";
  const std::string problem = dir + "problem.pddl";
  const CliResult r = run_cli({"plan", domain, problem, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("algorithm"),
            "lazy-gbfs(ff-unit,goalcount) then gbfs(ff-unit,goalcount)+novelty+deferred(all)+"
            "lookahead");
  const nlohmann::json& stats = j.at("statistics");
  EXPECT_EQ(stats.at("restarts"), 1);
  EXPECT_GT(stats.at("deferred").get<long>(), 0) << stats.dump();
  EXPECT_GT(stats.at("lookahead_states").get<long>(), 0) << stats.dump();
  const CliResult v = run_cli({"validate", domain, problem, write("plan.txt", j.at("plan_text"))});
  EXPECT_EQ(v.code, 0) << v.out << v.err;
}

TEST_F(PlanCommand, RestartStallSetsTheStallRestart) {
  // With an expansion budget far above the search, only a stall restarts it: FF plateaus on
  // gripper, so one expansion without a better value restarts, and 0 switches the stall off.
  auto restarts = [&](const char* stall) {
    const CliResult r = run_cli({"plan", domain_, problem_, "--restart-after", "1000000",
                                 "--restart-stall", stall, "--json"});
    EXPECT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(validate(j.at("plan_text")).code, 0);
    return j.at("statistics").at("restarts").get<int>();
  };
  EXPECT_EQ(restarts("1"), 1);
  EXPECT_EQ(restarts("0"), 0);
  for (const char* bad : {"-1", "abc", "1.5"}) {
    SCOPED_TRACE(bad);
    const CliResult r = run_cli({"plan", domain_, problem_, "--restart-stall", bad});
    EXPECT_EQ(r.code, static_cast<int>(ExitCode::Usage)) << r.err;
    EXPECT_NE(r.err.find("--restart-stall"), std::string::npos) << r.err;
  }
  const CliResult help = run_cli({"plan", "--help"});
  EXPECT_NE(help.out.find("--restart-stall"), std::string::npos) << help.out;
}

TEST_F(PlanCommand, UnsolvableTaskExitsOne) {
  // Reachable state space is tiny and has no state with the ball in both grippers.
  const std::string p =
      write("p.pddl", gripper_problem(1, "(and (carry b1 left) (carry b1 right))"));
  const CliResult r = run_cli({"plan", domain_, p});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::NoSolution)) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("status: unsolvable"), std::string::npos) << r.err;
  const CliResult j = run_cli({"plan", domain_, p, "--json"});
  EXPECT_EQ(j.code, static_cast<int>(ExitCode::NoSolution));
  EXPECT_EQ(nlohmann::json::parse(j.out).at("status"), "unsolvable");
}

TEST_F(PlanCommand, TimeLimitExitsTwoAndNodeLimitThree) {
  // Impossible but relaxed-reachable goal over ~4^12 states: neither search ends by itself soon.
  const std::string p =
      write("p.pddl", gripper_problem(12, "(and (carry b1 left) (carry b1 right))"));
  const CliResult t = run_cli({"plan", domain_, p, "--time-limit", "0.2"});
  EXPECT_EQ(t.code, static_cast<int>(ExitCode::TimedOut)) << t.err;
  EXPECT_NE(t.err.find("status: timeout"), std::string::npos) << t.err;
  for (const char* search : {"portfolio", "gbfs", "wastar:3"}) {
    SCOPED_TRACE(search);
    const CliResult n =
        run_cli({"plan", domain_, p, "--node-limit", "50", "--search", search, "--json"});
    EXPECT_EQ(n.code, static_cast<int>(ExitCode::ResourceLimit)) << n.err;
    const nlohmann::json j = nlohmann::json::parse(n.out);
    EXPECT_EQ(j.at("statistics").at("expanded"), 50);
  }
}

TEST_F(PlanCommand, BadInputExitCodes) {
  const CliResult search = run_cli({"plan", domain_, problem_, "--search", "astar"});
  EXPECT_EQ(search.code, static_cast<int>(ExitCode::Usage));
  EXPECT_NE(search.err.find("unknown algorithm 'astar'"), std::string::npos) << search.err;
  const CliResult heuristics = run_cli({"plan", domain_, problem_, "--search", "gbfs(hmax)"});
  EXPECT_EQ(heuristics.code, static_cast<int>(ExitCode::Usage));
  EXPECT_EQ(run_cli({"plan", domain_, problem_, "--restart-after", "-1"}).code,
            static_cast<int>(ExitCode::Usage));
  EXPECT_EQ(run_cli({"plan", domain_}).code, static_cast<int>(ExitCode::Usage));

  const CliResult missing = run_cli({"plan", domain_, dir_ + "/nope.pddl"});
  EXPECT_EQ(missing.code, static_cast<int>(ExitCode::NoInput));
  EXPECT_NE(missing.err.find("nope.pddl"), std::string::npos) << missing.err;

  const std::string broken = write("broken.pddl",
                                   "(define (problem g) (:domain gripper)\n  (:objects rooma - "
                                   "room\n  (:init (at-robby rooma))");
  const CliResult malformed = run_cli({"plan", domain_, broken});
  EXPECT_EQ(malformed.code, static_cast<int>(ExitCode::DataError));
  EXPECT_NE(malformed.err.find(broken + ":"), std::string::npos) << malformed.err;
  EXPECT_EQ(malformed.out, "");

  const std::string unknown = write("unknown.pddl", gripper_problem(1, "(at b7 roomb)"));
  const CliResult undefined = run_cli({"plan", domain_, unknown});
  EXPECT_EQ(undefined.code, static_cast<int>(ExitCode::DataError));
  EXPECT_NE(undefined.err.find("undefined object 'b7'"), std::string::npos) << undefined.err;
}

TEST_F(PlanCommand, PaperPickUpExcerptIsALocatedError) {
  const std::string dom = write("dom.pddl", kPaperExcerpt);
  const std::string prob = write("prob.pddl",
                                 "(define (problem p) (:domain manipulation) (:objects b - movable "
                                 "t - static g0 - grasp) (:init (on b t) (handempty)) (:goal "
                                 "(holding b g0)))");
  const CliResult r = run_cli({"plan", dom, prob});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::DataError)) << r.err;
  EXPECT_EQ(r.out, "");
  // The first use of ?g: line 16, the column of "?g" inside "([checkTransit ?x ?y ?g])".
  const std::string text = kPaperExcerpt;
  const std::size_t at = text.find("?g]");
  const std::size_t line_start = text.rfind('\n', at) + 1;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const int column = 1 + static_cast<int>(at - line_start);
  EXPECT_EQ(line, 16);
  const std::string expected = dom + ":" + std::to_string(line) + ":" + std::to_string(column) +
                               ": error: undefined variable ?g (in scope: ?x, ?y, ?q)";
  EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  // The validator reads the domain with the same parser and reports the same place.
  const CliResult v = run_cli({"validate", dom, prob, write("plan.txt", "")});
  EXPECT_EQ(v.code, static_cast<int>(ExitCode::DataError));
  EXPECT_NE(v.err.find(expected), std::string::npos) << v.err;
}

}  // namespace
}  // namespace attache
