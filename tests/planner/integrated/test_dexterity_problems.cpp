// Table II end-to-end on two instances of the dexterity problem set (scenes/dexterity): a cube
// into a top hole, and a rear cube into a hole with the board, which only works as a regrasp
// (the side grasp that reaches under the board cannot put a cube into a hole). Both must come
// out solved and valid; the second checks the shape of the plan the layout was built for
// (docs/scenes.md, dexterity).

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "planner/integrated/integrated_planner.h"

namespace attache::integrated {
namespace {

const std::string kRoot = ATTACHE_SOURCE_DIR;

IntegratedOptions options() {
  IntegratedOptions o;
  o.threads = 1;
  o.informed = true;
  o.time_limit_seconds = 300;  // wall clock: generous for a loaded CI machine
  return o;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(DexterityProblems, FrontCubeGoesIntoItsTopHole) {
  const IntegratedResult r =
      plan_problem_file(kRoot + "/scenes/dexterity/dexterity-01.pddl", options());
  ASSERT_TRUE(r.solved) << symbolic::to_string(r.status);
  EXPECT_TRUE(r.valid) << r.invalid_reason;
  ASSERT_EQ(r.plan.size(), 2u);
  EXPECT_TRUE(starts_with(r.plan[0], "(pick-up cube_front front_top1 top_")) << r.plan[0];
  EXPECT_TRUE(starts_with(r.plan[1], "(put-down cube_front front_hole top_")) << r.plan[1];
}

TEST(DexterityProblems, RearCubeUnderTheBoardIsRegrasped) {
  IntegratedOptions o = options();
  o.scene_override = kRoot + "/scenes/dexterity_board.yaml";
  const IntegratedResult r = plan_problem_file(kRoot + "/scenes/dexterity/dexterity-05.pddl", o);
  ASSERT_TRUE(r.solved) << symbolic::to_string(r.status);
  EXPECT_TRUE(r.valid) << r.invalid_reason;
  ASSERT_EQ(r.plan.size(), 4u);
  // Under the board only the side grasp reaches the rear cube ...
  EXPECT_TRUE(starts_with(r.plan[0], "(pick-up cube_rear1 rear_top1 side_0")) << r.plan[0];
  // ... it is put down on a staging top in front of the board ...
  EXPECT_TRUE(starts_with(r.plan[1], "(put-down cube_rear1 left_top2 side_0") ||
              starts_with(r.plan[1], "(put-down cube_rear1 right_top2 side_0"))
      << r.plan[1];
  // ... and picked again from above, the only grasp that goes into a hole.
  EXPECT_TRUE(starts_with(r.plan[2], "(pick-up cube_rear1 ")) << r.plan[2];
  EXPECT_NE(r.plan[2].find(" top_"), std::string::npos) << r.plan[2];
  EXPECT_TRUE(starts_with(r.plan[3], "(put-down cube_rear1 front_hole top_")) << r.plan[3];
}

TEST(DexterityProblems, LazyRoadmapIsBuiltOnlyWhenAMoveNeedsIt) {
  // nodes=0 grow=100: no roadmap at init; dexterity-01's moves (front cube, top grasps) all
  // connect without one, so none is grown — with nodes=100 the run pays for 100 nodes first.
  std::ifstream in(kRoot + "/scenes/dexterity/dexterity-01.pddl");
  ASSERT_TRUE(in) << "scenes/dexterity/dexterity-01.pddl";
  std::stringstream text;
  text << in.rdbuf();
  const std::string lazy =
      std::regex_replace(text.str(), std::regex("nodes=[0-9]+( grow=[0-9]+)?"), "nodes=0 grow=100");
  ASSERT_NE(lazy.find("nodes=0 grow=100"), std::string::npos);
  const std::string path = ::testing::TempDir() + "dexterity-01-lazy.pddl";
  std::ofstream(path) << lazy;
  const IntegratedResult r = plan_problem_file(path, options());
  ASSERT_TRUE(r.solved) << symbolic::to_string(r.status);
  EXPECT_TRUE(r.valid) << r.invalid_reason;
  EXPECT_LT(r.stats.roadmap_nodes, 100);
}

}  // namespace
}  // namespace attache::integrated
