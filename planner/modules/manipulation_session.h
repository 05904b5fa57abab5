#pragma once
// The geometric side of the manipulation modules (paper §III): one scene, one motion planner with
// a roadmap reused across calls, and the cache that hands a checker's trajectory to the matching
// applicator. Knows nothing of the symbolic planner: the module entry points
// (manipulation_module.cpp) translate callbacks into GeometricSnapshots and call this.
//
// Determinism: every call's seed is derived from the problem seed and the call itself (kind,
// arguments, state values), and the roadmap grows the same way for the same call sequence, so a
// run with the same seed and the same search order repeats exactly.

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/scene.h"
#include "planner/modules/domain_encoding.h"
#include "planner/modules/failure_memo.h"
#include "planner/modules/geometric_knowledge.h"
#include "planner/modules/geometric_snapshot.h"
#include "planner/modules/module_options.h"
#include "planner/modules/path_recertifier.h"
#include "planner/motion/motion_types.h"

namespace attache::motion {
class MotionPlanner;
class ClearanceWorld;
}  // namespace attache::motion

namespace attache::manipulation {

/// Set (non-empty, not "0") to print every geometric call to stderr.
inline constexpr const char* kTraceVariable = "ATTACHE_TRACE_MODULES";

/// A checker's outcome, kept for the applicator and the final plan.
struct GeometricResult {
  bool ok = false;
  motion::PlanStatus status = motion::PlanStatus::NoPath;
  std::string message;
  motion::Trajectory trajectory;
  std::vector<double> q_after;  ///< arm fluents after the action
  std::vector<double>
      q_goal;  ///< grasp (transit) / placing (transfer, before the retreat) configuration
  std::array<double, kPoseFluents> pose_after;  ///< target's pose fluents after the action
  motion::MotionStats stats;
};

struct SessionStats {
  long transit_calls = 0, transfer_calls = 0;  ///< checker calls (exact)
  long transit_failures = 0, transfer_failures = 0;
  long apply_calls = 0;
  long cache_hits = 0;         ///< applicator / replay calls served from the checker's cache
  long cache_misses = 0;       ///< ... that had to plan again
  long relaxed_calls = 0;      ///< heuristic (relaxed) checker calls
  long quick_rejects = 0;      ///< transfers refused without motion planning (place not in scene)
  long occupancy_rejects = 0;  ///< transfers refused: another movable stands at the place
  long learned_rejects = 0;    ///< calls refused: the memo holds the failure as proven (no IK, ...)
  long budget_retries = 0;     ///< calls given a short budget: same goal ran out of work before
  long restarts = 0;           ///< attempts after a call's first (ModuleOptions::attempts)
  long relaxed_rejects = 0;    ///< relaxed calls answered "no" from what was learnt
  long preference_rejects = 0;  ///< ... "no" for an untried grasp where another one worked
  long home_returns = 0;        ///< put-downs that end back at the initial configuration
  long static_probes = 0;       ///< goal failures checked again with the other movables away
  long static_proofs = 0;       ///< ... that failed there too (refused in any state from then on)
  long reused = 0;              ///< calls answered by an earlier state's re-certified trajectory
  long reuse_rejects = 0;       ///< earlier trajectories the re-certification refused
  long reuse_stops =
      0;  ///< re-certifications stopped (cancel, CPU-time limit, work limit): not re-used
  /// Calls that ended TimedOut: cut by the per-call CPU-time safety limit (budget=,
  /// kDefaultCallBudget), not by their work budget. Non-zero: the run may depend on the load.
  long timed_out_calls = 0;
  double motion_seconds = 0;
  double prepare_seconds = 0;  ///< initial roadmap
  /// Process CPU time [s]: the initial roadmap (built by prepare(), at init), and every
  /// checker/applicator call that planned (a roadmap built by the first call included).
  double prepare_cpu_seconds = 0, geometry_cpu_seconds = 0;
};

/// One step of the plan as the exit replay reconstructs it.
struct ReplayStep {
  std::string action;             ///< "pick-up" / "put-down"
  std::vector<std::string> args;  ///< PDDL objects
  int target = -1, place = -1, grasp = -1;
  bool cached = false;
  GeometricResult result;
  GeometricSnapshot before, after;
};

class ManipulationSession {
 public:
  /// Loads the scene (relative paths against options.base_dir, the working directory,
  /// $ATTACHE_DATA_DIR, the source tree), applies the safety distance and builds the planner.
  /// Throws attache::Error for a missing or bad scene.
  explicit ManipulationSession(const ModuleOptions& options);
  ~ManipulationSession();

  const Scene& scene() const { return *scene_; }
  const DomainEncoding& encoding() const { return *encoding_; }
  const ModuleOptions& options() const { return options_; }

  /// Condition checker: plans (or finds in the cache) the motion. `grasp` indexes grasps().
  /// A call that ends TimedOut (the CPU-time safety limit, budget=) or Cancelled is a "no" for
  /// this call only, not cached: the same call in the same state plans again (a TimedOut one
  /// with another seed) until it has been cut kMaxTimedOutTries times; only then is the cut
  /// result the state's answer. The reference stays valid until the next check/apply.
  const GeometricResult& check(CallKind kind, const GeometricSnapshot& state, int target, int place,
                               int grasp);
  /// The heuristic's relaxed question (TFD/M relaxed = 1): could the call succeed in some state
  /// the relaxed plan reaches? "No" for a start place as put-down target; with
  /// ModuleOptions::knowledge also for a grasp that failed at this place before while another
  /// grasp has not (so the relaxed plan, and the preferred operators, try that one), and (with
  /// ModuleOptions::prefer_known) for a pick-up grasp not yet known to work at this place while
  /// another one is — each only where it cuts no way of the object to a place or grasp
  /// (FailureMemo::relaxed_refusal). Else "yes".
  bool relaxed_check(CallKind kind, int target, int place, int grasp);
  /// Effect applicator: the checker's result for the same call (planned again on a miss).
  const GeometricResult& apply(CallKind kind, const GeometricSnapshot& state, int target, int place,
                               int grasp);

  /// Replays a plan from `initial`: every step's result from the cache (or planned again).
  /// Steps are (action name, PDDL argument names). Unknown actions/objects throw
  /// std::invalid_argument.
  std::vector<ReplayStep> replay(
      const GeometricSnapshot& initial,
      const std::vector<std::pair<std::string, std::vector<std::string>>>& plan);

  /// Builds the initial roadmap now (else the first motion query does); initManipulation calls
  /// it so the build is a phase of its own before the search. False if the cancel flag stopped
  /// it (the next query tries again).
  bool prepare();

  const SessionStats& stats() const { return stats_; }
  const KnowledgeStats& knowledge_stats() const { return knowledge_->stats(); }
  /// Checker and applicator calls so far (progress reports).
  long calls() const { return stats_.transit_calls + stats_.transfer_calls + stats_.apply_calls; }
  /// Flag polled by every motion query; set from any thread to cancel. Not owned; may be null.
  void set_cancel_flag(const std::atomic<bool>* flag) { cancel_ = flag; }
  int roadmap_nodes() const;
  int roadmap_edges() const;
  /// The motion options in effect (what the planner was built with / each call passes), for the
  /// report: RoadmapConnector's tree_work_fraction and QueryOptions::max_goal_candidates.
  double tree_work_fraction() const;
  int max_goal_candidates() const;
  std::size_t cached_results() const { return cache_.size(); }
  /// Places the relaxed check treats as never usable for a put-down (ModuleOptions::informed:
  /// neither free initially nor anybody's initial place); 0 without informed=1.
  int never_free_places() const { return never_free_places_; }

  /// The snapshot after a successful result of `kind` on `target` with `grasp`.
  GeometricSnapshot successor(const GeometricSnapshot& state, CallKind kind, int target, int grasp,
                              const GeometricResult& result) const;

 private:
  GeometricResult plan(CallKind kind, const GeometricSnapshot& state, int target, int place,
                       int grasp, const std::string& key);
  /// Refusals that need no motion query (start place, occupied place, a failure the memo holds
  /// as proven); true and `r` filled if the call is refused.
  bool fail_fast(CallKind kind, const GeometricSnapshot& state, int target, int place, int grasp,
                 GeometricResult& r);
  /// The motion query of a call, restarted with a new seed while it ends NoPath for want of
  /// work, within `attempts` shares of q.work_budget (attempt_shares()).
  motion::MotionResult query_with_restarts(CallKind kind, const motion::WorldState& world,
                                           int target, int place, const std::string& grasp_name,
                                           const std::string& key, int attempts,
                                           motion::QueryOptions q);
  /// The same call's successful trajectory from an earlier state that differs only in other
  /// movables' poses, re-certified against those (path_recertifier.h); true and `r` filled if
  /// one passes.
  bool reuse(CallKind kind, const GeometricSnapshot& state, int target, int place, int grasp,
             GeometricResult& r);
  /// Remembers a successful result for reuse().
  void remember(CallKind kind, const GeometricSnapshot& state, int target, int place, int grasp,
                const GeometricResult& r);
  /// After a GoalInCollision in `world`: whether the goal fails with every movable but the
  /// target (and the held one) out of the way too — then statics decide it.
  bool fails_without_movables(CallKind kind, const motion::WorldState& world, int target, int place,
                              const std::string& grasp_name, motion::QueryOptions q,
                              std::uint64_t work_used);
  /// Appends the way back to the scene's initial (home) configuration to a put-down.
  void return_home(const motion::WorldState& world, int target, const motion::QueryOptions& q,
                   motion::MotionResult& mr);
  ModuleOptions options_;
  std::shared_ptr<Scene> scene_;
  std::unique_ptr<DomainEncoding> encoding_;
  std::shared_ptr<const motion::ClearanceWorld> world_;
  std::unique_ptr<motion::MotionPlanner> planner_;
  std::unique_ptr<GeometricKnowledge> knowledge_;
  FailureMemo memo_;
  std::vector<int> scene_places_;  ///< encoded places that are scene places (relaxed_check)
  int never_free_places_ = 0;
  long grown_nodes_ = 0;  ///< roadmap nodes added by growth in all calls (FailureMemo's clock)
  /// Keeps a planned result as the answer of `key` (cache_) unless it proves nothing (check()).
  const GeometricResult& keep(const std::string& key, GeometricResult r);
  std::unordered_map<std::string, GeometricResult> cache_;
  std::unordered_map<std::string, int> timed_out_;  ///< call key -> times the CPU limit cut it
  GeometricResult uncached_;                        ///< the last result keep() did not cache
  /// Successful results by the call without the other movables' poses (reuse_key()), oldest
  /// first, with the poses they were planned with.
  struct Reusable {
    std::vector<std::array<double, kPoseFluents>> poses;
    GeometricResult result;
  };
  std::unordered_map<std::string, std::vector<Reusable>> reusable_;
  std::unique_ptr<PathRecertifier> recertifier_;
  SessionStats stats_;
  bool prepared_ = false;
  bool trace_ = false;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace attache::manipulation
