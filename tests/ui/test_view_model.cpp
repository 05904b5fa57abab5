// The viewer's data model without GL: goals, plan previews (timeline, held objects) and the
// distance backend on the bundled scenes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "tests/ui/screenshot_fixtures.h"
#include "ui/distance_backend.h"
#include "ui/distance_overlay.h"
#include "ui/goal.h"
#include "ui/plan_preview.h"

namespace attache::ui {
namespace {

std::vector<DistanceSegment> segments_at(const std::vector<double>& distances) {
  std::vector<DistanceSegment> out;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    DistanceSegment s;
    s.a = "link_" + std::to_string(i);
    s.b = "wall";
    s.p_W_a = Vec3(0.1 * double(i), 0, 1);
    s.p_W_b = s.p_W_a + Vec3(distances[i], 0, 0);
    s.distance = distances[i];
    out.push_back(s);
  }
  return out;
}

TEST(DistanceOverlay, LabelsOnlyTheClosestPairsWithinTheWarningDistance) {
  // Unsorted on purpose: the overlay orders by distance.
  const auto segments = segments_at({0.30, 0.04, 0.005, 0.06, 0.02, 0.20, 0.05, 0.03});
  DistanceStyle style;
  style.labels = true;
  style.max_labels = 4;
  FrameContent frame;
  add_distance_overlay(segments, style, frame);
  EXPECT_EQ(frame.lines.size(), 3 * segments.size());  // every line, with its two end dots
  ASSERT_EQ(frame.labels.size(), 4u);
  const std::vector<std::string> expected{"5.0 mm", "2.00 cm", "3.00 cm", "4.00 cm"};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(frame.labels[i].text, expected[i]);
    EXPECT_GT(frame.labels[i].priority, 0) << "above scene labels";
    if (i > 0) EXPECT_LT(frame.labels[i].priority, frame.labels[i - 1].priority);
    // Only the closest pair's label insists on being drawn in a crowded view.
    EXPECT_EQ(frame.labels[i].optional, i > 0);
  }

  // Far from everything: the closest pair alone is labelled.
  FrameContent far;
  add_distance_overlay(segments_at({0.5, 0.25, 0.4}), style, far);
  ASSERT_EQ(far.labels.size(), 1u);
  EXPECT_EQ(far.labels[0].text, "25.0 cm");
  EXPECT_FALSE(far.labels[0].optional);

  // Two fingers 2 cm apart at the same distance from one wall get one label; the same
  // distance half a metre away gets its own.
  auto twins = segments_at({0.03, 0.03, 0.03});
  twins[1].p_W_a = twins[0].p_W_a + Vec3(0, 0.02, 0);
  twins[1].p_W_b = twins[1].p_W_a + Vec3(0.03, 0, 0);
  twins[2].p_W_a = twins[0].p_W_a + Vec3(0, 0.5, 0);
  twins[2].p_W_b = twins[2].p_W_a + Vec3(0.03, 0, 0);
  FrameContent pair;
  add_distance_overlay(twins, style, pair);
  EXPECT_EQ(pair.lines.size(), 3 * twins.size());
  ASSERT_EQ(pair.labels.size(), 2u);
  EXPECT_GT((pair.labels[0].anchor_W - pair.labels[1].anchor_W).norm(), 0.4);

  style.labels = false;
  FrameContent none;
  add_distance_overlay(segments, style, none);
  EXPECT_TRUE(none.labels.empty());
}

TEST(Goals, OnePlacePerObjectAndNewGoalReplacesOld) {
  std::vector<Goal> goals;
  std::string why;
  EXPECT_TRUE(add_goal(goals, {"red_box", "table2_p1"}));
  EXPECT_FALSE(add_goal(goals, {"blue_box", "table2_p1"}, &why));
  EXPECT_NE(why.find("red_box"), std::string::npos);
  EXPECT_TRUE(add_goal(goals, {"red_box", "table3_p2"}));
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0].place, "table3_p2");
  EXPECT_TRUE(add_goal(goals, {"blue_box", "table2_p1"}));
  EXPECT_EQ(goal_formula(goals), "(and (on red_box table3_p2) (on blue_box table2_p1))");
  EXPECT_EQ(goals[0].label(), "Put red_box on table3_p2");
}

TEST(Goals, MenuOffersEveryOtherPlaceOfEveryMovable) {
  auto scene = testing::load_bundled_scene("tables.yaml");
  const auto goals = possible_goals(*scene);
  EXPECT_EQ(goals.size(), scene->movables.size() * (scene->places.size() - 1));
  for (const auto& g : goals) {
    const auto& m = scene->movables[movable_index(*scene, g.object)];
    EXPECT_NE(g.place, m.initial_place);
  }
}

TEST(PlanPreview, TimelineInterpolatesWithinSteps) {
  auto scene = testing::load_bundled_scene("tables.yaml");
  auto plan = testing::demo_preview(scene);
  ASSERT_EQ(plan->num_steps(), 2);
  EXPECT_DOUBLE_EQ(plan->duration(), 2 * testing::kDemoStepSeconds);
  EXPECT_EQ(plan->step_at(0.1), 0);
  EXPECT_EQ(plan->step_at(testing::kDemoStepSeconds + 0.1), 1);
  const auto& traj = plan->steps()[0].trajectory;
  const Eigen::VectorXd mid = plan->state_at(0.5 * testing::kDemoStepSeconds).q;
  EXPECT_LT((mid - 0.5 * (traj.front().q + traj.back().q)).norm(), 1e-9);
  EXPECT_LT((plan->state_at(plan->duration() + 5).q - scene->q_initial).norm(), 1e-9);
}

TEST(PlanPreview, HeldObjectFollowsTheGripperAndStaysWhereReleased) {
  auto scene = testing::load_bundled_scene("tables.yaml");
  auto demo = testing::demo_preview(scene);
  std::vector<PlanStepPreview> steps = demo->steps();
  steps[0].grasp_at_end = "red_box";
  steps[1].release_at_end = "red_box";
  PlanPreview plan(scene, steps);
  const int red = movable_index(*scene, "red_box");
  const WorldState before = plan.state_at(0.5 * testing::kDemoStepSeconds);
  EXPECT_FALSE(before.holding());
  const WorldState carrying = plan.state_at(1.5 * testing::kDemoStepSeconds);
  EXPECT_EQ(carrying.held, red);
  const WorldState after = plan.state_before(2);
  EXPECT_FALSE(after.holding());
  // Carried back to where the grasp happened from the reach pose: back at q_initial, the box
  // moved with the tool, so it is no longer at its file pose.
  EXPECT_GT((after.X_WO[red].translation() - scene->movables[red].X_WO.translation()).norm(), 0.05);
}

TEST(PlanPreview, RejectsUnknownObjectsAndWrongSizes) {
  auto scene = testing::load_bundled_scene("tables.yaml");
  std::vector<PlanStepPreview> steps = testing::demo_preview(scene)->steps();
  steps[0].grasp_at_end = "no_such_box";
  EXPECT_THROW(PlanPreview(scene, steps), ParseError);
  steps = testing::demo_preview(scene)->steps();
  steps[0].trajectory[1].q = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(PlanPreview(scene, steps), ParseError);
}

TEST(DistanceBackend, LinesEndOnTheBodiesAndFollowTheArm) {
  auto scene = testing::load_bundled_scene("tables.yaml");
  auto backend = make_distance_backend(scene);
  ASSERT_TRUE(backend->available()) << backend->unavailable_reason();
  auto plan = testing::demo_preview(scene);
  const auto at_start = backend->distances(plan->state_at(0));
  ASSERT_FALSE(at_start.empty());
  for (const auto& s : at_start) {
    EXPECT_NEAR((s.p_W_a - s.p_W_b).norm(), s.distance, 1e-6) << s.a << " - " << s.b;
    EXPECT_FALSE(s.a.empty());
    EXPECT_FALSE(s.b.empty());
  }
  // Moving the arm changes the lines of the moved links (the base keeps its clearance).
  const auto reaching = backend->distances(plan->state_at(testing::kDemoStepSeconds));
  double largest_change = 0;
  for (const auto& a : at_start)
    for (const auto& b : reaching)
      if (a.a == b.a) largest_change = std::max(largest_change, std::abs(a.distance - b.distance));
  EXPECT_GT(largest_change, 0.01);
}

}  // namespace
}  // namespace attache::ui
