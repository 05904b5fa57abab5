#pragma once
// Value types of motion queries: world state in, trajectory or failure reason out.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "planner/motion/plan_control.h"
#include "planner/motion/trajectory.h"

namespace attache::motion {

/// Expected outcomes of a query (not errors).
enum class PlanStatus {
  Success,
  StartInvalid,     ///< the start configuration is closer than the safety distance to something
  NoIkSolution,     ///< no arm configuration reaches the required tool pose
  GoalInCollision,  ///< every goal configuration (or its straight approach) is not clear
  NoPath,           ///< the roadmap, grown to its per-query budget, connects no goal
  TimedOut,         ///< the time budget ran out
  Cancelled,        ///< the cancellation token was set
};

/// Stable lower-case name ("success", "start_invalid", ...), used in JSON output.
const char* to_string(PlanStatus status);

/// Why a stopped call stopped: Cancelled, NoPath (work budget used up: deterministic) or
/// TimedOut (wall clock). Precondition: control.should_stop().
PlanStatus stop_status(const PlanControl& control);

/// What the planner needs to know about the world beyond the scene file: the arm, where each
/// movable stands, and what the gripper holds.
struct WorldState {
  Eigen::VectorXd q;            ///< arm configuration
  std::vector<Isometry3> X_WM;  ///< pose of every scene movable (index = Scene::movables)
  int held = -1;                ///< index of the held movable, or -1
  std::string held_grasp;       ///< name of the grasp it is held with
};

struct QueryOptions {
  std::uint64_t seed = 1;  ///< IK restarts and shortcutting; the roadmap has its own seed
  /// Deterministic budget in work units: configurations whose clearance is evaluated (roadmap
  /// samples, edge and approach midpoints, path vertices; MotionStats::work) during the query.
  /// Exhausting it gives NoPath — the same on every run with the same seed, whatever the load.
  /// 0 = no limit.
  std::uint64_t work_budget = 0;
  /// [s] wall clock for the whole query (0 = no limit). Load-dependent: results cut by it
  /// (TimedOut) are not reproducible, so give deterministic callers a work budget and keep
  /// this only as an outer safety limit.
  double time_budget = 10.0;
  /// Roadmap nodes a query may add when the current roadmap connects no goal; exhausting it
  /// gives NoPath.
  int max_new_nodes = 3000;
  int ik_solutions = 8;  ///< distinct goal configurations to try per tool pose
  int ik_attempts = 48;  ///< IK restarts per tool pose
  /// Usable goals (clear, with a certified approach/lowering) collected before the roadmap
  /// search; IK solutions beyond are not examined. Solutions come nearest to the start first.
  int max_goal_candidates = 2;
  bool shortcut = true;
  PlanControl control;
};

struct MotionStats {
  double seconds = 0;          ///< whole query
  double roadmap_seconds = 0;  ///< building/growing the roadmap during this query
  double ik_seconds = 0;       ///< goal generation (IK and straight approach motions)
  double search_seconds = 0;   ///< graph search with lazy checks
  double shortcut_seconds = 0;
  int shortcut_attempts = 0;  ///< shortcut trials (ShortcutStats::attempts)
  int shortcuts_accepted = 0;
  int roadmap_nodes = 0;  ///< after the query
  int roadmap_edges = 0;
  int nodes_added = 0;   ///< by growth during the query
  int searches = 0;      ///< A* runs (one per lazy-check failure, plus one)
  int tree_samples = 0;  ///< rounds of the certified trees (ConnectorOptions::trees), if used
  int tree_nodes = 0;    ///< configurations they added
  int ik_solutions = 0;
  int goal_candidates = 0;         ///< valid goals offered to the search
  std::uint64_t pair_queries = 0;  ///< distance lower-bound queries during the query
  std::uint64_t work = 0;          ///< work units used (see QueryOptions::work_budget)
  std::uint64_t factor_cache_hits = 0;
  double path_length_raw = 0;  ///< joint-space length before shortcutting
  double path_length = 0;      ///< after
};

struct MotionResult {
  PlanStatus status = PlanStatus::NoPath;
  std::string message;  ///< human-readable reason (failures) or summary
  /// Timed waypoints from the start to the end configuration (empty unless Success).
  Trajectory trajectory;
  /// The piecewise-straight certified path the trajectory follows.
  std::vector<Eigen::VectorXd> path;
  /// path[free_begin] .. path[free_end] is the free-space part (roadmap or trees, shortcut):
  /// after the lift (and withdraw) of a transfer, before the approach / lowering and retreat.
  /// Its ends are the joint-space query a generic planner would be given (bench_motion).
  std::size_t free_begin = 0, free_end = 0;
  /// Transit: the grasp configuration. Transfer: the placing configuration (before retreat).
  Eigen::VectorXd q_goal;
  /// Last configuration of the trajectory (transfer: after the retreat).
  Eigen::VectorXd q_final;
  /// Pose of the handled object at the end: transit: where it is grasped; transfer: X_WP.
  Isometry3 X_WO_final = Isometry3::Identity();
  MotionStats stats;

  bool ok() const { return status == PlanStatus::Success; }
};

}  // namespace attache::motion
