// End-to-end integrated planning on a few fast instances (CI runs only these): the symbolic
// search with the geometric modules, symbolic and FCL validation, plan.json, bad input, the
// batch aggregation and its Markdown table beside the paper's figures.

#include <gtest/gtest.h>

#include <atomic>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/kinematics.h"
#include "core/scene_loader.h"
#include "planner/integrated/batch_runner.h"
#include "planner/integrated/geometric_validator.h"
#include "planner/integrated/integrated_planner.h"
#include "planner/integrated/occupancy.h"
#include "planner/modules/domain_encoding.h"
#include "planner/modules/place_occupancy.h"

namespace attache::integrated {
namespace {

const std::string kRoot = ATTACHE_SOURCE_DIR;

IntegratedOptions fast_options() {
  IntegratedOptions o;
  o.threads = 2;
  o.time_limit_seconds = 120;
  return o;
}

TEST(IntegratedPlanner, DefaultTablesGoalIsSolvedAndValid) {
  int progress_calls = 0;
  IntegratedOptions o = fast_options();
  o.progress = [&](const IntegratedProgress& p) {
    ++progress_calls;
    EXPECT_GE(p.elapsed_seconds, 0.0);
  };
  const IntegratedResult r =
      plan_scene_goal(kRoot + "/scenes/tables.yaml", "(on red_box table2_p1)", o);
  ASSERT_TRUE(r.solved) << symbolic::to_string(r.status);
  EXPECT_TRUE(r.symbolic_valid) << r.invalid_reason;
  EXPECT_TRUE(r.geometric_valid) << r.invalid_reason;
  ASSERT_EQ(r.plan.size(), 2u);
  EXPECT_EQ(r.plan[0].rfind("(pick-up red_box table1_p1", 0), 0u) << r.plan[0];
  EXPECT_EQ(r.plan[1].rfind("(put-down red_box table2_p1", 0), 0u) << r.plan[1];
  ASSERT_EQ(r.geometry.steps.size(), 2u);
  for (const StepGeometry& s : r.geometry.steps) {
    EXPECT_EQ(s.status, "success");
    EXPECT_GE(s.q.size(), 2u);
    EXPECT_EQ(s.t.size(), s.q.size());
  }
  EXPECT_EQ(r.geometry.steps[0].held_after, 0);  // red_box is movable 0 of the scene
  EXPECT_EQ(r.geometry.steps[1].held_after, -1);
  EXPECT_GT(r.geometric.samples, 100);
  EXPECT_GT(r.stats.roadmap_nodes, 0);
  EXPECT_GE(r.stats.trajectory_cache_hits, 2);
  EXPECT_EQ(r.stats.trajectory_cache_misses, 0);

  const auto j = nlohmann::json::parse(plan_json(r));
  EXPECT_TRUE(j["solved"].get<bool>());
  EXPECT_EQ(j["steps"].size(), 2u);
  EXPECT_EQ(j["steps"][1]["poses_after"]["red_box"].size(), 12u);
  EXPECT_FALSE(nlohmann::json::parse(plan_json(r, -1, false)).contains("steps"));
}

TEST(IntegratedPlanner, ClassTwoMovesTheBlockerFirstWithKnowledge) {
  // class2-01: red_box onto table2_p2, where blue_box stands. With geometric knowledge the
  // heuristic sees the blocker (free places from the scene) and the search moves it first.
  IntegratedOptions o = fast_options();
  o.informed = true;
  const IntegratedResult r = plan_problem_file(kRoot + "/scenes/tables/class2-01.pddl", o);
  ASSERT_TRUE(r.solved) << symbolic::to_string(r.status);
  EXPECT_TRUE(r.valid) << r.invalid_reason;
  ASSERT_EQ(r.plan.size(), 4u);
  EXPECT_EQ(r.plan[0].rfind("(pick-up blue_box table2_p2", 0), 0u) << r.plan[0];
  EXPECT_EQ(r.plan[3].rfind("(put-down red_box table2_p2", 0), 0u) << r.plan[3];
  // Few geometric calls: at most a handful fail (a grasp the search could not know about).
  EXPECT_LE(r.stats.failed_checks, 4);
  EXPECT_LE(r.stats.geometric_checks, 20);
}

TEST(GeometricValidator, CatchesWhatThePlanDoesNotKeep) {
  // A valid plan, then the same trajectories against a stricter safety distance and with an
  // obstacle put where the arm passes: the dense check must fail both, naming the step.
  const IntegratedResult r =
      plan_scene_goal(kRoot + "/scenes/tables.yaml", "(on red_box table2_p1)", fast_options());
  ASSERT_TRUE(r.valid) << r.invalid_reason;
  const GeometricValidation& ok = r.geometric;
  EXPECT_GT(ok.samples, 0);
  EXPECT_LE(ok.pair_distances, ok.samples * 200);  // measured only where margins run out
  auto scene = std::make_shared<Scene>(load_scene(kRoot + "/scenes/tables.yaml"));
  EXPECT_TRUE(GeometricValidator(scene).validate(r.geometry).valid);

  // A safety distance just above the closest approach breaks the plan. FCL measures exactly only
  // up to clearance_range_end, so when no pair came that close the distance is raised in steps of
  // that range until it breaks (each step before it passed, so the check is not merely strict).
  auto strict = std::make_shared<Scene>(*scene);
  const double safety = scene->options.safety_distance;
  const double step = GeometricValidator::kMeasureRange;
  double tried =
      ok.min_clearance < ok.clearance_range_end
          ? ok.min_clearance + GeometricValidator::kTolerance + GeometricValidator::kMaxPointStep
          : safety + step;
  constexpr int kMaxSteps = 40;
  GeometricValidation tight;
  int steps = 0;
  for (; steps < kMaxSteps; ++steps, tried += step) {
    strict->options.safety_distance = tried;
    tight = GeometricValidator(strict).validate(r.geometry);
    if (!tight.valid) break;
  }
  ASSERT_FALSE(tight.valid) << "still valid at a safety distance of " << tried << " m";
  // A measured minimum is exact: just above it must already fail.
  if (ok.min_clearance < ok.clearance_range_end) EXPECT_EQ(steps, 0);
  EXPECT_NE(tight.reason.find("apart"), std::string::npos) << tight.reason;

  // After the pick-up, green_box stands where the tool is halfway along the put-down.
  const StepGeometry& put = r.geometry.steps[1];
  const Eigen::VectorXd q_mid = put.q[put.q.size() / 2];
  KinematicsData kin(*scene->robot);
  forward_kinematics(*scene->robot, scene->X_WR, q_mid, kin);
  PlanGeometry blocked = r.geometry;
  const auto green =
      static_cast<std::size_t>(scene->find_movable("green_box") - &scene->movables[0]);
  blocked.steps[0].X_WM_after[green].translation() =
      kin.X_WL[scene->robot->tool_link()].translation();
  blocked.steps[1].X_WM_after[green] = blocked.steps[0].X_WM_after[green];
  const GeometricValidation hit = GeometricValidator(scene).validate(blocked);
  EXPECT_FALSE(hit.valid);
  EXPECT_EQ(hit.failed_step, 1) << hit.reason;
  EXPECT_NE(hit.reason.find("green_box"), std::string::npos) << hit.reason;

  // A raised cancel flag stops the check: unfinished, so not valid, and no step is blamed.
  const std::atomic<bool> cancel{true};
  const GeometricValidation stopped = GeometricValidator(scene).validate(r.geometry, &cancel);
  EXPECT_TRUE(stopped.cancelled);
  EXPECT_FALSE(stopped.valid);
  EXPECT_EQ(stopped.failed_step, -1);
  EXPECT_LT(stopped.samples, ok.samples);
}

TEST(Occupancy, FreePlacesComeFromTheSceneGeometry) {
  // Nine objects on twelve places: exactly the three empty ones are free.
  const Scene scene = load_scene(kRoot + "/scenes/tables.yaml");
  const manipulation::DomainEncoding enc(scene);
  const std::vector<bool> free =
      manipulation::free_places(scene, enc, scene.options.safety_distance);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < free.size(); ++i)
    if (free[i]) names.push_back(enc.places()[i].name);
  EXPECT_EQ(names, (std::vector<std::string>{"table1_p4", "table2_p1", "table2_p4"}));
  // Moving blue_box off table2_p2 frees it.
  Scene moved = scene;
  moved.find_movable("blue_box")->X_WO.translation().z() += 1.0;
  EXPECT_TRUE(manipulation::free_places(
      moved, enc, moved.options.safety_distance)[enc.find_place("table2_p2")]);
}

// --informed hands the modules informed=1, with the (free ...) facts' occupancy: the test scene's
// covered_place (under a cover standing at an explicit pose, nobody's initial place) is the one
// place the relaxed check never routes a put-down through; without it every place is usable.
TEST(Occupancy, InformedRunsTellTheModulesWhichPlacesNeverBecomeFree) {
  const std::string scene = kRoot + "/tests/planner/integrated/scenes/never_free_place.yaml";
  for (const bool informed : {true, false}) {
    IntegratedOptions o = fast_options();
    o.informed = informed;
    const IntegratedResult r = plan_scene_goal(scene, "(on target goal_place)", o);
    ASSERT_TRUE(r.solved) << symbolic::to_string(r.status);
    EXPECT_TRUE(r.valid) << r.invalid_reason;
    EXPECT_EQ(r.stats.never_free_places, informed ? 1 : 0);
    EXPECT_EQ(nlohmann::json::parse(plan_json(r))["stats"]["never_free_places"].get<int>(),
              informed ? 1 : 0);
  }
}

// The (free ...) facts are computed with the safety distance the modules run with (safety=, here
// from --safety), not the scene file's: both sides then agree on which places never become free.
// In the test scene the file's 0.11 m lets the target's footprint cover goal_place, so goal_place
// never becomes free; with safety=0.01 it is free in the facts and in the modules' count alike,
// and the goal is solved. Facts made with the file's safety would leave that run without
// (free goal_place): no plan.
TEST(Occupancy, TheFreeFactsUseTheModulesSafetyDistance) {
  const std::string scene =
      kRoot + "/tests/planner/integrated/scenes/never_free_place_wide_safety.yaml";
  {
    const Scene wide = load_scene(scene);
    const manipulation::DomainEncoding enc(wide);
    ASSERT_FALSE(manipulation::free_places(
        wide, enc, wide.options.safety_distance)[enc.find_place("goal_place")])
        << "the scene's safety distance should let the target cover goal_place";
  }
  // With the file's safety the modules count goal_place never free too. The count is made when
  // the modules load the scene; the run is cut after a second (with no way to free goal_place,
  // and a roadmap built 0.11 m clear of everything, it would only run into its time limit).
  constexpr double kCutAfter = 1.0;  // [s]
  IntegratedOptions o = fast_options();
  o.time_limit_seconds = kCutAfter;
  const IntegratedResult covered = plan_scene_goal(scene, "(on target goal_place)", o);
  EXPECT_FALSE(covered.solved);
  EXPECT_EQ(covered.stats.never_free_places, 2);  // covered_place and goal_place

  constexpr double kNarrowSafety = 0.01;  // [m] the base scene's: goal_place is free
  o.safety_distance = kNarrowSafety;
  o.time_limit_seconds = fast_options().time_limit_seconds;
  const IntegratedResult narrow = plan_scene_goal(scene, "(on target goal_place)", o);
  ASSERT_TRUE(narrow.solved) << symbolic::to_string(narrow.status)
                             << ": the facts did not follow safety=" << kNarrowSafety;
  EXPECT_TRUE(narrow.valid) << narrow.invalid_reason;
  EXPECT_EQ(narrow.stats.never_free_places, 1);  // covered_place only
  EXPECT_EQ(nlohmann::json::parse(plan_json(narrow))["stats"]["never_free_places"].get<int>(), 1);
}

TEST(IntegratedPlanner, CancelledBeforeStartStops) {
  std::atomic<bool> cancel{true};
  IntegratedOptions o = fast_options();
  o.cancel = &cancel;
  const IntegratedResult r =
      plan_scene_goal(kRoot + "/scenes/tables.yaml", "(on red_box table2_p1)", o);
  EXPECT_EQ(r.status, symbolic::SearchStatus::Cancelled);
  EXPECT_FALSE(r.solved);
}

TEST(IntegratedPlanner, BadGoalIsLocatedInTheGoalText) {
  try {
    plan_scene_goal(kRoot + "/scenes/tables.yaml", "(on red_box nowhere)", fast_options());
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().file, "--goal");
    EXPECT_GT(e.where().column, 1);
  }
  EXPECT_THROW(plan_problem_file(kRoot + "/scenes/tables/no-such.pddl", fast_options()), Error);
}

TEST(BatchReport, AggregatesAndPrintsBesideThePaper) {
  std::vector<RunResult> runs;
  for (int i = 0; i < 4; ++i) {
    RunResult r;
    r.problem = "scenes/tables/class1-01.pddl";
    r.solved = r.valid = i != 3;
    r.seconds = 1.0 + i;
    r.cpu_seconds = 0.5 + i;
    r.geometric_checks = 4;
    r.relaxed_calls = 700;
    r.plan_length = 2;
    r.peak_mb = 50 + i;
    if (i == 3) r.error = "time limit";
    runs.push_back(r);
  }
  const auto rows = aggregate(runs);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].key, "class1-01");
  EXPECT_EQ(rows[0].valid, 3);
  EXPECT_DOUBLE_EQ(rows[0].mean, 2.5);
  EXPECT_DOUBLE_EQ(rows[0].median, 2.5);
  EXPECT_DOUBLE_EQ(rows[0].max, 4.0);
  EXPECT_DOUBLE_EQ(rows[0].peak_mb, 53);
  EXPECT_DOUBLE_EQ(rows[0].cpu_median, 2.0);
  EXPECT_DOUBLE_EQ(rows[0].cpu_max, 3.5);
  const PaperFigures paper = load_paper_figures(kRoot + "/scenes/paper_results.yaml");
  ASSERT_EQ(paper.at("class1-01").at("").first, 3.48);
  ASSERT_EQ(paper.at("dexterity-11").at("with").first, 978.35);
  const std::string md = format_markdown(rows, paper);
  EXPECT_NE(md.find("3.48 ± 1.23"), std::string::npos) << md;
  EXPECT_NE(md.find("3/4"), std::string::npos) << md;
  EXPECT_NE(md.find("time limit"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2.00 | 3.50 |"), std::string::npos) << md;  // CPU median, max
  EXPECT_NE(md.find("| 4.0 (0.0) | 700 |"), std::string::npos) << md;
  EXPECT_NE(format_csv(rows).find("class1-01,,4,3,3,0,"), std::string::npos);
}

}  // namespace
}  // namespace attache::integrated
