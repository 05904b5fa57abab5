// `attache-cli default`: the headless main job `bash setup.sh run` performs without a display.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "tests/app/cli_runner.h"

namespace attache {
namespace {

using nlohmann::json;
using test::run_cli;

const std::string kScenes = std::string(ATTACHE_SOURCE_DIR) + "/scenes";

TEST(DefaultCommand, SummarisesTheBundledTablesScene) {
  const auto r = run_cli({"default"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Scene 'tables'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Robot 'attache_arm': 7 DOF"), std::string::npos) << r.out;
  // Same figures scene-info reports for the file itself.
  const auto info = run_cli({"scene-info", kScenes + "/tables.yaml", "--json"});
  ASSERT_EQ(info.code, 0) << info.err;
  const int environment = json::parse(info.out)["environment_triangles"];
  EXPECT_NE(r.out.find("Environment: " + std::to_string(environment) + " triangles"),
            std::string::npos)
      << r.out;
}

TEST(DefaultCommand, JsonPlansTheDefaultGoal) {
  const auto r = run_cli({"default", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["job"], "plan-default-goal");
  EXPECT_EQ(j["summary"]["scene"], "tables");
  EXPECT_EQ(j["summary"]["robot"]["dof"], 7);
  EXPECT_EQ(j["result"]["solved"], true);
  EXPECT_EQ(j["result"]["valid"], true);
}

TEST(DefaultCommand, BadSceneExitCodes) {
  const auto missing = run_cli({"default", "--scene", "missing.yaml"});
  EXPECT_EQ(missing.code, static_cast<int>(ExitCode::NoInput));
  EXPECT_NE(missing.err.find("missing.yaml"), std::string::npos) << missing.err;
  EXPECT_EQ(run_cli({"default", "--scene"}).code, static_cast<int>(ExitCode::Usage));
  EXPECT_EQ(run_cli({"default", "extra"}).code, static_cast<int>(ExitCode::Usage));
  EXPECT_EQ(run_cli({"default", "--time-limit", "0"}).code, static_cast<int>(ExitCode::Usage));
}

}  // namespace
}  // namespace attache
