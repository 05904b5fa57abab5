// FailureMemo without geometry: which failures refuse a call in which state, and the relaxed
// check's preference for a pick-up grasp known to work at a place.

#include <gtest/gtest.h>

#include <vector>

#include "planner/modules/failure_memo.h"

namespace attache::manipulation {
namespace {

constexpr char kTransit = 't', kTransfer = 'f';
constexpr int kTarget = 0, kStart = 1;
const std::vector<int> kGrasps = {0, 1, 2};
const std::vector<int> kPlaces = {1, 2, 3};  // kStart and two places a regrasp could use

GeometricSnapshot state_with_target_at(double x) {
  GeometricSnapshot s;
  s.q.assign(7, 0.0);
  s.poses.resize(2);
  s.poses[0].fill(0.0);
  s.poses[1].fill(0.0);
  s.poses[0][3] = x;
  return s;
}

TEST(FailureMemo, NothingIsPreferredBeforeAGraspWorked) {
  FailureMemo memo;
  for (int g : kGrasps)
    EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, g, kGrasps, kPlaces));
  // A proven failure of one grasp is the relaxed check's other rule, not a preference.
  memo.record(GoalId{kTransit, kTarget, kStart, 0}, state_with_target_at(0.5),
              motion::PlanStatus::GoalInCollision, 0);
  for (int g : kGrasps)
    EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, g, kGrasps, kPlaces));
}

TEST(FailureMemo, AGraspThatWorkedIsPreferredOverTheUntriedOnesAtItsPlaceOnly) {
  FailureMemo memo;
  memo.record_success(GoalId{kTransit, kTarget, kStart, 0});
  EXPECT_TRUE(memo.succeeded_somewhere(GoalId{kTransit, kTarget, kStart, 0}));
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, 0, kGrasps, kPlaces));
  EXPECT_TRUE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces));
  EXPECT_TRUE(memo.prefers_other_grasp(kTarget, kStart, 2, kGrasps, kPlaces));
  // At another place nothing is known: every grasp stays possible there.
  for (int g : kGrasps) EXPECT_FALSE(memo.prefers_other_grasp(kTarget, 2, g, kGrasps, kPlaces));
  // Another object is not concerned.
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget + 1, kStart, 1, kGrasps, kPlaces));
  // Once the untried grasp has worked too, neither ranks behind the other.
  memo.record_success(GoalId{kTransit, kTarget, kStart, 1});
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces));
}

TEST(FailureMemo, APreferredGraspThatFailedThereLaterStopsRankingOthersBehindIt) {
  FailureMemo memo;
  memo.record_success(GoalId{kTransit, kTarget, kStart, 0});
  ASSERT_TRUE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces));
  // The same pick proven impossible in another state (e.g. an object moved over it).
  memo.record(GoalId{kTransit, kTarget, kStart, 0}, state_with_target_at(0.5),
              motion::PlanStatus::NoIkSolution, 0);
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces));
}

TEST(FailureMemo, APreferredGraspThatCanBePutDownNowhereElseReleasesTheOthers) {
  FailureMemo memo;
  const GeometricSnapshot holding = state_with_target_at(0.5);
  memo.record_success(GoalId{kTransit, kTarget, kStart, 0});
  // Its put-down is impossible at place 2 (proof) and ran out of work at place 3 (no proof):
  // place 3 may still take it, so the untried grasps still rank behind it.
  memo.record(GoalId{kTransfer, kTarget, 2, 0}, holding, motion::PlanStatus::NoIkSolution, 0);
  memo.record(GoalId{kTransfer, kTarget, 3, 0}, holding, motion::PlanStatus::NoPath, 0);
  EXPECT_TRUE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces));
  // Proven impossible at place 3 too: with this grasp the target can only go back where it
  // was, so no grasp is refused by the preference any more (else the heuristic would see a
  // dead end where another grasp may succeed).
  memo.record(GoalId{kTransfer, kTarget, 3, 0}, holding, motion::PlanStatus::GoalInCollision, 0);
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces));
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, 2, kGrasps, kPlaces));
}

}  // namespace
}  // namespace attache::manipulation
