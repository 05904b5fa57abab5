// FailureMemo without geometry: which failures refuse a call in which state, and the relaxed
// check's preference for a pick-up grasp known to work at a place.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "planner/modules/failure_memo.h"

namespace attache::manipulation {
namespace {

constexpr char kTransit = static_cast<char>(CallKind::Transit);
constexpr char kTransfer = static_cast<char>(CallKind::Transfer);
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

bool refused(FailureMemo& memo, char kind, int at, int g, const std::vector<int>& places,
             int start) {
  return memo.relaxed_refusal(GoalId{kind, kTarget, at, g}, kGrasps, places, start, true) !=
         FailureMemo::RelaxedRefusal::None;
}

// Places the target can reach from `start` (on a place) in the relaxed task the memo's answers
// leave (relaxed_refusal: steering away and the preference).
std::vector<int> reachable_places(FailureMemo& memo, int start, const std::vector<int>& places) {
  std::vector<int> on{start};
  std::vector<int> held;
  for (bool grew = true; grew;) {
    grew = false;
    for (int at : std::vector<int>(on))
      for (int g : kGrasps)
        if (std::find(held.begin(), held.end(), g) == held.end() &&
            !refused(memo, kTransit, at, g, places, start)) {
          held.push_back(g);
          grew = true;
        }
    for (int g : std::vector<int>(held))
      for (int to : places)
        if (std::find(on.begin(), on.end(), to) == on.end() &&
            !refused(memo, kTransfer, to, g, places, start)) {
          on.push_back(to);
          grew = true;
        }
  }
  std::sort(on.begin(), on.end());
  return on;
}

TEST(FailureMemo, NothingIsPreferredBeforeAGraspWorked) {
  FailureMemo memo;
  for (int g : kGrasps)
    EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, g, kGrasps, kPlaces, kStart));
  // A proven failure of one grasp is the relaxed check's other rule, not a preference.
  memo.record(GoalId{kTransit, kTarget, kStart, 0}, state_with_target_at(0.5),
              motion::PlanStatus::GoalInCollision, 0);
  for (int g : kGrasps)
    EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, g, kGrasps, kPlaces, kStart));
}

TEST(FailureMemo, AGraspThatWorkedIsPreferredOverTheUntriedOnesAtItsPlaceOnly) {
  FailureMemo memo;
  memo.record_success(GoalId{kTransit, kTarget, kStart, 0});
  EXPECT_TRUE(memo.succeeded_somewhere(GoalId{kTransit, kTarget, kStart, 0}));
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, 0, kGrasps, kPlaces, kStart));
  EXPECT_TRUE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces, kStart));
  EXPECT_TRUE(memo.prefers_other_grasp(kTarget, kStart, 2, kGrasps, kPlaces, kStart));
  // At another place nothing is known: every grasp stays possible there.
  for (int g : kGrasps)
    EXPECT_FALSE(memo.prefers_other_grasp(kTarget, 2, g, kGrasps, kPlaces, kStart));
  // Another object is not concerned.
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget + 1, kStart, 1, kGrasps, kPlaces, kStart));
  // Once the untried grasp has worked too, neither ranks behind the other.
  memo.record_success(GoalId{kTransit, kTarget, kStart, 1});
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces, kStart));
}

TEST(FailureMemo, APreferredGraspThatFailedThereLaterStopsRankingOthersBehindIt) {
  FailureMemo memo;
  memo.record_success(GoalId{kTransit, kTarget, kStart, 0});
  ASSERT_TRUE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces, kStart));
  // The same pick proven impossible in another state (e.g. an object moved over it).
  memo.record(GoalId{kTransit, kTarget, kStart, 0}, state_with_target_at(0.5),
              motion::PlanStatus::NoIkSolution, 0);
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces, kStart));
}

TEST(FailureMemo, APreferredGraspThatCanBePutDownNowhereElseReleasesTheOthers) {
  FailureMemo memo;
  const GeometricSnapshot holding = state_with_target_at(0.5);
  memo.record_success(GoalId{kTransit, kTarget, kStart, 0});
  // Its put-down is impossible at place 2 (proof) and ran out of work at place 3 (no proof):
  // place 3 may still take it, so the untried grasps still rank behind it.
  memo.record(GoalId{kTransfer, kTarget, 2, 0}, holding, motion::PlanStatus::NoIkSolution, 0);
  memo.record(GoalId{kTransfer, kTarget, 3, 0}, holding, motion::PlanStatus::NoPath, 0);
  EXPECT_TRUE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces, kStart));
  // Proven impossible at place 3 too: with this grasp the target can only go back where it
  // was, so not every other grasp is refused by the preference any more (else the heuristic
  // would see a dead end where another grasp may succeed).
  memo.record(GoalId{kTransfer, kTarget, 3, 0}, holding, motion::PlanStatus::GoalInCollision, 0);
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces, kStart) &&
               memo.prefers_other_grasp(kTarget, kStart, 2, kGrasps, kPlaces, kStart));
  EXPECT_EQ(reachable_places(memo, kStart, kPlaces), kPlaces);
}

// The reviewer's counter-example: grasp 0 picked the target at its start S and at P and Q and
// put it down at P and Q, and its put-down at the goal G is proven impossible. Some other grasp
// must stay pickable at S, P or Q, else the relaxed task cannot reach (on target G) although
// picking with grasp 1 and putting down at G may work: the state would be a dead end.
TEST(FailureMemo, ThePreferenceNeverRefusesTheOnlyWayToAPlace) {
  constexpr int kS = 1, kP = 2, kQ = 3, kG = 4;
  const std::vector<int> places = {kP, kQ, kG};
  FailureMemo memo;
  for (int at : {kS, kP, kQ}) memo.record_success(GoalId{kTransit, kTarget, at, 0});
  for (int at : {kP, kQ}) memo.record_success(GoalId{kTransfer, kTarget, at, 0});
  memo.record(GoalId{kTransfer, kTarget, kG, 0}, state_with_target_at(0.5),
              motion::PlanStatus::NoIkSolution, 0);
  // The preference still ranks some untried grasps behind grasp 0, but not all of them.
  int preferred = 0;
  for (int at : {kS, kP, kQ})
    for (int g : {1, 2}) preferred += memo.prefers_other_grasp(kTarget, at, g, kGrasps, places, kS);
  EXPECT_GT(preferred, 0);
  EXPECT_LT(preferred, 6);
  EXPECT_EQ(reachable_places(memo, kS, places), (std::vector<int>{kS, kP, kQ, kG}));
}

// What the preference is for (dexterity-11): the known grasp cannot put the target down at G,
// but a regrasp at P, where it has not picked, can. Refusing the untried grasps at S loses no
// place, so they stay ranked behind it there.
TEST(FailureMemo, ThePreferenceStaysWhereARegraspStillReachesEveryPlace) {
  constexpr int kS = 1, kP = 2, kG = 4;
  const std::vector<int> places = {kP, kG};
  FailureMemo memo;
  memo.record_success(GoalId{kTransit, kTarget, kS, 0});
  memo.record_success(GoalId{kTransfer, kTarget, kP, 0});
  memo.record(GoalId{kTransfer, kTarget, kG, 0}, state_with_target_at(0.5),
              motion::PlanStatus::NoIkSolution, 0);
  EXPECT_TRUE(memo.prefers_other_grasp(kTarget, kS, 1, kGrasps, places, kS));
  EXPECT_TRUE(memo.prefers_other_grasp(kTarget, kS, 2, kGrasps, places, kS));
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kP, 1, kGrasps, places, kS));
  EXPECT_EQ(reachable_places(memo, kS, places), (std::vector<int>{kS, kP, kG}));
  // Once the known grasp has picked it at P too, ranking every untried grasp behind it at S and
  // P would leave no way to G: one of them stays possible.
  memo.record_success(GoalId{kTransit, kTarget, kP, 0});
  int preferred = 0;
  for (int at : {kS, kP})
    for (int g : {1, 2}) preferred += memo.prefers_other_grasp(kTarget, at, g, kGrasps, places, kS);
  EXPECT_LT(preferred, 4);
  EXPECT_EQ(reachable_places(memo, kS, places), (std::vector<int>{kS, kP, kG}));
}

// A goal failure proves a call impossible for one world only (the other objects' poses): grasps
// 0 and 1 found no clear goal at the start S while another object stood beside it, and grasp 2,
// untried there, can be put down nowhere the target is wanted (no IK at G). Steering the relaxed
// check to grasp 2 at S in every state would leave no way to G at all, also in the states where
// the other object has moved away and grasps 0 and 1 may pick it: each of those states would be
// a dead end for the heuristic.
TEST(FailureMemo, AGoalFailureInOneWorldNeverMakesAnotherWorldADeadEnd) {
  constexpr int kS = 1, kG = 4;
  const std::vector<int> places = {kG};
  FailureMemo memo;
  const GeometricSnapshot blocked = state_with_target_at(0.5);
  for (int g : {0, 1})
    memo.record(GoalId{kTransit, kTarget, kS, g}, blocked, motion::PlanStatus::GoalInCollision, 0);
  memo.record(GoalId{kTransfer, kTarget, kG, 2}, blocked, motion::PlanStatus::NoIkSolution, 0);
  EXPECT_EQ(reachable_places(memo, kS, places), (std::vector<int>{kS, kG}));
  // Where grasp 2 can be put down at another place P, a regrasp there reaches G: steering grasps
  // 0 and 1 away from S cuts no way to a place, so it stays.
  constexpr int kP = 2;
  const std::vector<int> with_p = {kP, kG};
  memo.record_success(GoalId{kTransfer, kTarget, kP, 2});
  EXPECT_EQ(reachable_places(memo, kS, with_p), (std::vector<int>{kS, kP, kG}));
  EXPECT_TRUE(refused(memo, kTransit, kS, 0, with_p, kS));
  EXPECT_TRUE(refused(memo, kTransit, kS, 1, with_p, kS));
  // The proof that holds in every world is kept where not both can be: grasp 2 is not put
  // down at G in the relaxed plan, while grasps 0 and 1 may be.
  EXPECT_TRUE(refused(memo, kTransfer, kG, 2, places, kS));
  EXPECT_FALSE(refused(memo, kTransit, kS, 0, places, kS) &&
               refused(memo, kTransit, kS, 1, places, kS));
}

// Only grasp 0 picks the target at S (no IK for 1 and 2), and its put-down at G found no clear
// goal beside another object. A regrasp at P (S -> 0 -> P -> 1 -> G) would keep G reachable, so
// steering 0 away from G would look safe; but with the informed domain a put-down needs
// (free P), and P lies under another object's footprint and is nobody's initial place: it never
// becomes free. The only way to G is 0's put-down there, so it stays possible — else G is
// unreachable and every state a heuristic dead end, also those where the other object has moved.
TEST(FailureMemo, AWayThroughAPlaceThatNeverBecomesFreeKeepsNoOtherPlaceReachable) {
  constexpr int kS = 1, kP = 2, kG = 3;
  const std::vector<int> places = {kP, kG};
  FailureMemo memo;
  const GeometricSnapshot blocked = state_with_target_at(0.5);
  for (int g : {1, 2})
    memo.record(GoalId{kTransit, kTarget, kS, g}, blocked, motion::PlanStatus::NoIkSolution, 0);
  memo.record(GoalId{kTransfer, kTarget, kG, 0}, blocked, motion::PlanStatus::GoalInCollision, 0);
  // Every place usable (the plain domain): the regrasp at P keeps G reachable, 0 is steered away.
  ASSERT_TRUE(refused(memo, kTransfer, kG, 0, places, kS));
  ASSERT_EQ(reachable_places(memo, kS, places), (std::vector<int>{kS, kP, kG}));
  // Place ids 0..3: P is neither free initially nor anyone's initial place (S is the target's).
  const std::vector<bool> initially_free = {true, false, false, true};
  const std::vector<bool> freeable = FailureMemo::freeable_places(initially_free, {kS});
  EXPECT_EQ(freeable, (std::vector<bool>{true, true, false, true}));
  memo.set_freeable_places(freeable);
  EXPECT_FALSE(refused(memo, kTransfer, kG, 0, places, kS));
  // The proofs that hold in every world stay: S is left with grasp 0 only.
  EXPECT_TRUE(refused(memo, kTransit, kS, 1, places, kS));
  EXPECT_TRUE(refused(memo, kTransit, kS, 2, places, kS));
  // Every place usable again: the steering is back.
  memo.set_freeable_places({});
  EXPECT_TRUE(refused(memo, kTransfer, kG, 0, places, kS));
}

TEST(FailureMemo, APreferredGraspThatKeepsRunningOutOfWorkThereReleasesTheOthers) {
  FailureMemo memo;
  memo.record_success(GoalId{kTransit, kTarget, kStart, 0});
  ASSERT_TRUE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces, kStart));
  for (int k = 1; k < FailureMemo::kPreferenceBudgetFailures; ++k) {
    memo.record(GoalId{kTransit, kTarget, kStart, 0}, state_with_target_at(0.1 * k),
                motion::PlanStatus::NoPath, 0);
    EXPECT_TRUE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces, kStart));
  }
  // Budget failures elsewhere do not count.
  memo.record(GoalId{kTransit, kTarget, 2, 0}, state_with_target_at(0.5),
              motion::PlanStatus::NoPath, 0);
  EXPECT_TRUE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces, kStart));
  memo.record(GoalId{kTransit, kTarget, kStart, 0}, state_with_target_at(0.9),
              motion::PlanStatus::NoPath, 0);
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, 1, kGrasps, kPlaces, kStart));
  EXPECT_FALSE(memo.prefers_other_grasp(kTarget, kStart, 2, kGrasps, kPlaces, kStart));
}

}  // namespace
}  // namespace attache::manipulation
