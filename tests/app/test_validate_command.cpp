// attache-cli validate: verdicts, the JSON contract and the exit codes of bad input.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "tests/app/cli_runner.h"

namespace attache {
namespace {

namespace fs = std::filesystem;
using test::run_cli;

const char* const kDomain = R"((define (domain d)
  (:requirements :typing :durative-actions)
  (:types box place)
  (:predicates (on ?b - box ?p - place) (held ?b - box) (free))
  (:durative-action pick :parameters (?b - box ?p - place) :duration (= ?duration 2)
    :condition (and (at start (on ?b ?p)) (at start (free)))
    :effect (and (at start (not (free))) (at end (not (on ?b ?p))) (at end (held ?b)))))
)";
const char* const kProblem = R"((define (problem p) (:domain d)
  (:objects b1 b2 - box t - place) (:init (on b1 t) (on b2 t) (free)) (:goal (held b1))))";

class ValidateCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "attache-validate-XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
    domain_ = write("domain.pddl", kDomain);
    problem_ = write("problem.pddl", kProblem);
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
  std::string dir_, domain_, problem_;
};

TEST_F(ValidateCommand, ValidPlan) {
  const std::string plan = write("plan.txt", "0.000: (pick b1 t) [2.000]\n");
  const auto r = run_cli({"validate", domain_, problem_, plan});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "Plan valid: 1 step, makespan 2.000\n");
}

TEST_F(ValidateCommand, InvalidPlanNamesStepReasonAndCondition) {
  const std::string plan = write("plan.txt", "0: (pick b2 t) [2]\n2: (pick b1 t) [2]\n");
  const auto r = run_cli({"validate", domain_, problem_, plan});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::Invalid));
  EXPECT_EQ(r.out, plan +
                       ":2:1: plan invalid: step 2 (pick b1 t): at-start condition: (free) is "
                       "false [" +
                       domain_ + ":6:53]\n");
}

TEST_F(ValidateCommand, JsonContract) {
  const std::string plan = write("plan.txt", "0: (pick b2 t) [2]\n");
  const auto r = run_cli({"validate", domain_, problem_, plan, "--json"});
  EXPECT_EQ(r.code, static_cast<int>(ExitCode::Invalid));
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.at("valid").get<bool>());
  EXPECT_EQ(j.at("steps"), 1);
  EXPECT_EQ(j.at("steps_applied"), 1);
  EXPECT_DOUBLE_EQ(j.at("makespan").get<double>(), 2.0);
  EXPECT_EQ(j.at("failure").at("reason"), "the goal is not reached: (held b1) is false");
  EXPECT_TRUE(j.at("failure").at("step").is_null());
  EXPECT_TRUE(j.at("modules").is_array());
  const auto ok =
      run_cli({"validate", domain_, problem_, write("ok.txt", "(pick b1 t)\n"), "--json"});
  EXPECT_EQ(ok.code, 0);
  EXPECT_TRUE(nlohmann::json::parse(ok.out).at("valid").get<bool>());
  EXPECT_FALSE(nlohmann::json::parse(ok.out).contains("failure"));
}

TEST_F(ValidateCommand, BadInputExitCodes) {
  const std::string plan = write("plan.txt", "0: (pick b1 t) [2]\n");
  // 64: usage
  EXPECT_EQ(run_cli({"validate", domain_, problem_}).code, static_cast<int>(ExitCode::Usage));
  // 65: malformed plan, located
  const auto bad = run_cli({"validate", domain_, problem_, write("bad.txt", "0: (place b1 t)\n")});
  EXPECT_EQ(bad.code, static_cast<int>(ExitCode::DataError));
  EXPECT_NE(bad.err.find("bad.txt:1:5: error: undefined action 'place'"), std::string::npos)
      << bad.err;
  // 66: missing file
  EXPECT_EQ(run_cli({"validate", domain_, problem_, dir_ + "/none.txt"}).code,
            static_cast<int>(ExitCode::NoInput));
  // 67: a module library that is nowhere
  const std::string with_module =
      write("m.pddl", std::string(kDomain).replace(std::string(kDomain).find("(:predicates"), 0,
                                                   "(:modules (ok ?b - box conditionchecker "
                                                   "ok@libAttacheNoSuchModule.so))\n  "));
  const auto m = run_cli({"validate", with_module, problem_, plan, "--module-path", dir_});
  EXPECT_EQ(m.code, static_cast<int>(ExitCode::ModuleError));
  EXPECT_NE(m.err.find("module 'ok' (ok@libAttacheNoSuchModule.so): cannot load library"),
            std::string::npos)
      << m.err;
  EXPECT_NE(m.err.find(dir_ + "/libAttacheNoSuchModule.so"), std::string::npos) << m.err;
}

}  // namespace
}  // namespace attache
