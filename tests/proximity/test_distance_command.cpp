// `attache-cli distance`: JSON contract (a, b, distance, point_a, point_b), both engines agree,
// --pairs and --max-distance select what the engine's all-pairs query says, and bad
// configurations are usage errors with a clear message.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "core/error.h"
#include "core/scene_loader.h"
#include "proximity/distance_engine.h"

namespace attache {
namespace {

using nlohmann::json;

const std::string kTables = std::string(ATTACHE_SOURCE_DIR) + "/scenes/tables.yaml";

struct CliResult {
  int code = -1;
  std::string out, err;
};

CliResult run_cli(const std::vector<std::string>& args) {
  std::vector<std::string> storage{"attache-cli"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<const char*> argv;
  for (const std::string& a : storage) argv.push_back(a.c_str());
  std::ostringstream out, err;
  CliResult r;
  r.code = cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

json run_json(const std::vector<std::string>& args) {
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.code, 0) << r.err;
  return json::parse(r.out);
}

TEST(DistanceCommand, JsonListsEveryPairWithPointsAndMatchesTheEngine) {
  const json j = run_json({"distance", kTables, "--json"});
  ASSERT_TRUE(j.contains("pairs"));
  const json& pairs = j["pairs"];
  auto scene = std::make_shared<const Scene>(load_scene(kTables));
  const auto engine = proximity::make_distance_engine(proximity::EngineKind::Ours, scene);
  const proximity::SceneState s = proximity::SceneState::initial(*scene);
  ASSERT_EQ(pairs.size(), engine->pairs(proximity::PairSet::Robot, s).size());
  double previous = 0;
  for (const json& p : pairs) {
    for (const char* key : {"a", "b", "distance", "point_a", "point_b"})
      ASSERT_TRUE(p.contains(key)) << key;
    ASSERT_EQ(p["point_a"].size(), 3u);
    const Vec3 a(p["point_a"][0], p["point_a"][1], p["point_a"][2]);
    const Vec3 b(p["point_b"][0], p["point_b"][1], p["point_b"][2]);
    const double d = p["distance"];
    EXPECT_NEAR((b - a).norm(), d, 1e-9);
    EXPECT_GE(d, previous);  // nearest first
    previous = d;
  }
  const proximity::MinimumDistance m =
      engine->minimum_distance(s, proximity::PairSet::Robot, proximity::QueryRequest::exact());
  EXPECT_NEAR(pairs.front()["distance"].get<double>(), m.result.distance, 1e-12);
}

TEST(DistanceCommand, EnginesAgreeAndPairSetsNest) {
  const std::vector<std::string> q = {"--config", "0.3", "-0.2", "0.1", "1.2", "0", "-0.5", "0"};
  std::vector<std::string> base = {"distance", kTables, "--json"};
  base.insert(base.end(), q.begin(), q.end());
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return run_json(args);
  };
  const json ours = with({"--engine", "ours"});
  const json fcl = with({"--engine", "fcl"});
  ASSERT_EQ(ours["pairs"].size(), fcl["pairs"].size());
  EXPECT_EQ(ours["engine"], "ours");
  EXPECT_EQ(fcl["engine"], "fcl");
  EXPECT_NEAR(ours["pairs"][0]["distance"].get<double>(), fcl["pairs"][0]["distance"].get<double>(),
              1e-6);
  const json all = with({"--pairs", "all"});
  EXPECT_GT(all["pairs"].size(), ours["pairs"].size());
  const json near = with({"--max-distance", "0.2"});
  EXPECT_LT(near["pairs"].size(), ours["pairs"].size());
  for (const json& p : near["pairs"]) EXPECT_LT(p["distance"].get<double>(), 0.2);
  // Comma-separated configuration means the same.
  const json commas =
      run_json({"distance", kTables, "--json", "--config", "0.3,-0.2,0.1,1.2,0,-0.5,0"});
  EXPECT_EQ(commas["pairs"], ours["pairs"]);
  // Text output names the pair and the distance.
  std::vector<std::string> text_args = {"distance", kTables};
  text_args.insert(text_args.end(), q.begin(), q.end());
  const CliResult text = run_cli(text_args);
  EXPECT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find(ours["pairs"][0]["a"].get<std::string>()), std::string::npos);
}

TEST(DistanceCommand, BadConfigurationsAreUsageErrors) {
  const int usage = static_cast<int>(ExitCode::Usage);
  const CliResult short_q = run_cli({"distance", kTables, "--config", "0", "0"});
  EXPECT_EQ(short_q.code, usage);
  EXPECT_NE(short_q.err.find("needs 7 values"), std::string::npos) << short_q.err;
  EXPECT_NE(short_q.err.find("got 2"), std::string::npos) << short_q.err;
  const CliResult out_of_limits =
      run_cli({"distance", kTables, "--config", "0", "0", "0", "0", "0", "0", "100"});
  EXPECT_EQ(out_of_limits.code, usage);
  EXPECT_NE(out_of_limits.err.find("outside its limits"), std::string::npos) << out_of_limits.err;
  EXPECT_NE(out_of_limits.err.find("joint_7"), std::string::npos) << out_of_limits.err;
  const CliResult not_a_number =
      run_cli({"distance", kTables, "--config", "0", "0", "0", "x", "0", "0", "0"});
  EXPECT_EQ(not_a_number.code, usage);
  EXPECT_EQ(run_cli({"distance", kTables, "--engine", "pqp"}).code, usage);
  EXPECT_EQ(run_cli({"distance", kTables, "--pairs", "some"}).code, usage);
  EXPECT_EQ(run_cli({"distance", kTables, "--max-distance", "-1"}).code, usage);
  EXPECT_EQ(run_cli({"distance", "/nonexistent/scene.yaml"}).code,
            static_cast<int>(ExitCode::NoInput));
}

}  // namespace
}  // namespace attache
