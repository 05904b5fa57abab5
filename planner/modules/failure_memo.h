#pragma once
// What a session learns from failed geometric calls, each failure keyed by exactly what decides
// it, so the symbolic search does not pay for the same failure again from every new state:
//
//  * NoIkSolution: the tool pose alone decides it — the target's pose and the grasp for a pick-up,
//    the place and the grasp for a put-down (solve_ik sees no obstacle). Refused from then on,
//    whatever the other objects' poses and the arm's start.
//  * GoalInCollision: no IK solution, or none with a clear straight approach/lowering and retreat:
//    decided by the tool pose and every obstacle — keyed by all object poses (not the arm's start).
//    Both are approximations: the IK samples depend on the seed and the arm's start, so another
//    seed might find what these did not (docs/integration.md). If the static probe (the same
//    goal with every other movable out of the way) fails too, the failure is keyed by the tool
//    pose and the arm's start instead (record_static_collision). A call whose earlier attempt ran
//    out of work reports NoPath instead, so a retry's goal-stage failure is never recorded here.
//  * NoPath for want of work (the budget ran out): NOT a proof — another seed or a grown roadmap
//    may succeed (dexterity-11 without the board: a rear cube's top_3 pick that failed in one
//    state succeeded in the next). It never refuses a call. It only lowers the budget of a retry of
//    the same goal in a world with the same object poses while the roadmap has not grown since
//    (retry_work_share()); the relaxed check does not see it (failed_somewhere: proofs only),
//    except that repeated ones release the grasp preference (kPreferenceBudgetFailures).
//
// IK is a sampled search (motion::QueryOptions::ik_attempts restarts): "no IK" after all of them
// is taken as a proof here, as the module always has; docs/integration.md states it.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "planner/modules/geometric_snapshot.h"
#include "planner/motion/motion_types.h"

namespace attache::manipulation {

/// The two geometric calls: pick-up (transit, empty hand to the grasp) and put-down (transfer).
enum class CallKind : char { Transit = 't', Transfer = 'f' };

/// A geometric call's identity without the state: kind (a CallKind's character) and the
/// encoded (target, place, grasp).
struct GoalId {
  char kind = static_cast<char>(CallKind::Transit);
  int target = -1, place = -1, grasp = -1;
};

/// Not thread-safe; one per session.
class FailureMemo {
 public:
  /// Records a failed call in `state`; `roadmap_growth` counts the nodes roadmap growth has added
  /// in the session so far (not the start/goal nodes every query inserts). Statuses
  /// other than NoIkSolution, GoalInCollision and NoPath (start invalid, cancelled, timed out)
  /// are not learnt: they depend on the start or on the caller.
  void record(const GoalId& goal, const GeometricSnapshot& state, motion::PlanStatus status,
              long roadmap_growth);

  /// Records that `goal` has no usable goal configuration even with every other movable out of
  /// the way (ManipulationSession's static probe): refused from then on whatever the other
  /// objects' poses, but only from the same arm start (state.q) — the probe examined the IK
  /// solutions nearest that start, and a put-down's start (the grasp configuration) varies by
  /// state. Other seeds from that start are the same approximation as for NoIkSolution.
  void record_static_collision(const GoalId& goal, const GeometricSnapshot& state);

  /// The proven failure of `goal` in `state`, if one was learnt (NoIkSolution or
  /// GoalInCollision); else Success.
  motion::PlanStatus proven_failure(const GoalId& goal, const GeometricSnapshot& state) const;

  /// Share of the call's work budget a new call of `goal` in `state` gets: 1, or
  /// kBudgetRetryShare if the same goal already ran out of work with these object poses and the
  /// roadmap has not grown since (`roadmap_growth` as in record()) — the retry differs only in
  /// its seed and its start, so it gets one short attempt instead of the whole budget again.
  double retry_work_share(const GoalId& goal, const GeometricSnapshot& state,
                          long roadmap_growth) const;

  /// True if `goal` failed with a proof (NoIkSolution, GoalInCollision) at least once, in any
  /// state (the relaxed check's "tried here and failed").
  bool failed_somewhere(const GoalId& goal) const;

  /// Records that `goal` succeeded (in some state): the relaxed check's "known to work here".
  void record_success(const GoalId& goal);
  /// True if `goal` succeeded at least once, in any state.
  bool succeeded_somewhere(const GoalId& goal) const;

  /// The rule of the relaxed check's steering away from a grasp that failed (with a proof) at
  /// `goal`'s place: true if `goal` failed there and some grasp of `grasps` (the target's) has
  /// not — so the relaxed plan and the preferred operators use that one. A candidate refusal
  /// only: relaxed_refusal() applies it where it cuts no way to a place.
  bool steers_away(const GoalId& goal, const std::vector<int>& grasps) const;

  /// What the relaxed check refuses from what was learnt.
  enum class RelaxedRefusal { None, SteeredAway, Preference };

  /// The relaxed check's answer for `goal` (`grasps`: the target's, `places` those it can be put
  /// down at, `start_place` the one it starts on): SteeredAway or Preference if it refuses the
  /// call, else None. A call with a NoIkSolution proof is refused (SteeredAway): the tool pose
  /// alone decides it (the target at that place, or the place, with the grasp), whatever the
  /// other objects' poses, and the exact check refuses it from then on too. The others are
  /// candidates: the steering rule (steers_away) for calls with a GoalInCollision proof, then with
  /// `prefer_known` the preference (a pick-up grasp that has never worked at the place while
  /// another one has, that one without a proven failure there and with fewer than
  /// kPreferenceBudgetFailures budget failures). Each is applied, in that order, only if the
  /// target's part of the relaxed task (a graph of its picks and put-downs, from every start: on
  /// any place or held in any grasp; put-downs only onto places set_freeable_places() allows) still
  /// reaches every (on target place) and (holding target grasp) it reaches without any of them. A
  /// GoalInCollision proves a call impossible for one world only (the other objects' poses), while
  /// the relaxed check answers for every state: so what was learnt never makes the heuristic call a
  /// state a dead end that the exact checks' proofs do not. Cached per target until the memo learns
  /// something (or is asked with other grasps, places or start).
  RelaxedRefusal relaxed_refusal(const GoalId& goal, const std::vector<int>& grasps,
                                 const std::vector<int>& places, int start_place,
                                 bool prefer_known);

  /// The places a put-down can use in the relaxed task, per encoded place (index = place id): with
  /// the informed domain (manipulation_informed.pddl) a put-down onto p needs (free p), and only
  /// a pick-up from p adds it, so p is usable iff it is free initially or some object's initial
  /// place (freeable_places()); a place under another object's footprint elsewhere never
  /// becomes free. Empty (the default): every place, as in the plain domain. relaxed_refusal()'s
  /// graph has no put-down edge onto a place marked false, so a way through such a place never
  /// counts as keeping another place reachable. ManipulationSession sets it with informed=1
  /// (ModuleOptions::informed), from planner/modules/place_occupancy.h.
  void set_freeable_places(std::vector<bool> freeable);

  /// Per encoded place: initially free (`initially_free`, the (free p) facts the problem is
  /// generated with, planner/modules/place_occupancy.h) or the initial place of some object
  /// (`initial_places`, one per object; negative ones are ignored).
  static std::vector<bool> freeable_places(std::vector<bool> initially_free,
                                           const std::vector<int>& initial_places);

  /// True if relaxed_refusal(pick-up of `grasp`, prefer_known = true) is Preference.
  bool prefers_other_grasp(int target, int place, int grasp, const std::vector<int>& grasps,
                           const std::vector<int>& places, int start_place);

  /// Budget failures (NoPath) of a pick-up known to work at a place after which it no longer
  /// ranks the other grasps behind it there: a search that keeps running out of work on its
  /// way may not get through at all, and another grasp may.
  static constexpr int kPreferenceBudgetFailures = 2;

  /// Share of the budget for a retry that repeats a budget failure (see retry_work_share).
  static constexpr double kBudgetRetryShare = 0.25;

 private:
  std::unordered_map<std::string, motion::PlanStatus> proofs_;  ///< proof key → status
  std::unordered_map<std::string, long> budget_failures_;       ///< world key → growth then
  /// goal key → the proofs it failed with somewhere (flags, failure_memo.cpp)
  std::unordered_map<std::string, int> failed_goals_;
  std::unordered_set<std::string> succeeded_goals_;             ///< goal key
  std::unordered_map<std::string, int> budget_failure_counts_;  ///< goal key → NoPath count
  std::vector<bool> freeable_;  ///< set_freeable_places(); empty: every place
  /// Whether the preference refuses `grasp` (prefers_other_grasp without the safety check).
  bool ranks_behind_known(int target, int place, int grasp, const std::vector<int>& grasps) const;
  /// One target's refusals, as relaxed_refusal() applies them.
  struct Refusals {
    long version = -1;
    bool prefer_known = false;
    std::vector<int> grasps, places;  ///< the arguments they were computed for
    int start_place = -1;
    std::vector<int> at;  ///< places of the graph: `places`, then the start place if not among them
    std::vector<RelaxedRefusal> pick, put;  ///< per (index in at) * grasps + index in grasps
  };
  const Refusals& refusals(int target, const std::vector<int>& grasps,
                           const std::vector<int>& places, int start_place, bool prefer_known);
  std::unordered_map<int, Refusals> refusals_;  ///< target → its refusals at version_
  long version_ = 0;                            ///< bumped whenever the memo learns something
};

}  // namespace attache::manipulation
