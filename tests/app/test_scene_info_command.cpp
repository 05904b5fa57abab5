// `attache-cli scene-info`: the JSON keys other tools rely on (issue 2), consistent counts, and
// the documented exit codes for missing and malformed files and bad flags.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "tests/app/cli_runner.h"

namespace attache {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::run_cli;

const std::string kScenes = std::string(ATTACHE_SOURCE_DIR) + "/scenes";
constexpr int kRobotDof = 7;
constexpr int kRobotTriangles = 2404;

int code(ExitCode c) {
  return static_cast<int>(c);
}

json scene_info_json(const std::string& scene) {
  const auto r = run_cli({"scene-info", scene, "--json"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return json::parse(r.out);  // throws (and fails the test) if it is not one JSON document
}

/// The keys issue 2 promises, with their types, and counts that add up.
void expect_summary_contract(const json& j) {
  ASSERT_TRUE(j.is_object());
  ASSERT_TRUE(j.contains("robot"));
  const json& robot = j["robot"];
  EXPECT_TRUE(robot["name"].is_string());
  EXPECT_EQ(robot["dof"], kRobotDof);
  EXPECT_TRUE(robot["links"].is_number_unsigned());
  EXPECT_GE(robot["links"].get<int>(), kRobotDof + 1);
  EXPECT_EQ(robot["triangles"], kRobotTriangles);

  std::size_t total = 0;
  ASSERT_TRUE(j["static"].is_array());
  ASSERT_FALSE(j["static"].empty());
  for (const json& o : j["static"]) {
    EXPECT_TRUE(o["name"].is_string());
    ASSERT_TRUE(o["triangles"].is_number_unsigned());
    total += o["triangles"].get<std::size_t>();
  }
  ASSERT_TRUE(j["movable"].is_array());
  ASSERT_FALSE(j["movable"].empty());
  for (const json& o : j["movable"]) {
    EXPECT_TRUE(o["name"].is_string());
    ASSERT_TRUE(o["triangles"].is_number_unsigned());
    total += o["triangles"].get<std::size_t>();
    ASSERT_TRUE(o["grasps"].is_array());
    EXPECT_FALSE(o["grasps"].empty()) << o["name"];
    for (const json& g : o["grasps"]) EXPECT_TRUE(g.is_string());
  }
  ASSERT_TRUE(j["places"].is_array());
  for (const json& p : j["places"]) EXPECT_TRUE(p.is_string());
  EXPECT_EQ(j["environment_triangles"].get<std::size_t>(), total);
}

TEST(SceneInfoCommand, JsonContractOnEveryBundledScene) {
  for (const char* name : {"tables", "dexterity", "dexterity_board"}) {
    SCOPED_TRACE(name);
    expect_summary_contract(scene_info_json(kScenes + "/" + name + ".yaml"));
  }
}

TEST(SceneInfoCommand, TablesContent) {
  const json j = scene_info_json(kScenes + "/tables.yaml");
  EXPECT_EQ(j["places"].size(), 12u);
  EXPECT_EQ(j["movable"].size(), 9u);
  bool red_box = false;
  for (const json& o : j["movable"]) red_box |= o["name"] == "red_box";
  EXPECT_TRUE(red_box);
}

TEST(SceneInfoCommand, TextReportsRobotAndEnvironmentTriangles) {
  const auto r = run_cli({"scene-info", kScenes + "/dexterity.yaml"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = scene_info_json(kScenes + "/dexterity.yaml");
  EXPECT_NE(r.out.find("7 DOF"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(std::to_string(kRobotTriangles) + " collision triangles"),
            std::string::npos);
  EXPECT_NE(r.out.find("Environment: " + std::to_string(j["environment_triangles"].get<int>()) +
                       " triangles"),
            std::string::npos)
      << r.out;
}

TEST(SceneInfoCommand, MissingFileIsNoInput) {
  const auto r = run_cli({"scene-info", "no/such/scene.yaml"});
  EXPECT_EQ(r.code, code(ExitCode::NoInput));
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("no/such/scene.yaml: cannot read file"), std::string::npos) << r.err;
}

TEST(SceneInfoCommand, MalformedFileIsDataErrorWithLocation) {
  const fs::path file =
      fs::temp_directory_path() / ("attache_bad_scene_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << "robot:\n  urdf: robot/attache_arm.urdf\nstatics:\n  - {name: f, "
                         "geometry: {box: [1, 1]}}\n";
  const auto r = run_cli({"scene-info", file.string(), "--json"});
  fs::remove(file);
  EXPECT_EQ(r.code, code(ExitCode::DataError));
  EXPECT_TRUE(r.out.empty()) << "no partial JSON on failure";
  // Line 4 is "  - {name: f, geometry: {box: [1, 1]}}"; column 31 is the "[" of the short list.
  EXPECT_NE(r.err.find(file.string() + ":4:31: error: expected 3 numbers"), std::string::npos)
      << r.err;
}

TEST(SceneInfoCommand, BadUsageIsUsageError) {
  EXPECT_EQ(run_cli({"scene-info"}).code, code(ExitCode::Usage));
  EXPECT_EQ(run_cli({"scene-info", kScenes + "/tables.yaml", "--jsn"}).code, code(ExitCode::Usage));
  EXPECT_EQ(run_cli({}).code, code(ExitCode::Usage));
  EXPECT_EQ(run_cli({"no-such-command"}).code, code(ExitCode::Usage));
  const auto help = run_cli({"scene-info", "--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--json"), std::string::npos) << help.out;
}

}  // namespace
}  // namespace attache
