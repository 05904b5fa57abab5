#pragma once
// Transit, transfer and free-space queries for one scene (paper §III), with certified edges,
// a roadmap reused across queries, and lazily checked, cached movable/held-object geometry.
//
//   auto world = make_proximity_clearance_world(scene);            // our distance engine
//   MotionPlanner planner(scene, world);
//   WorldState state = planner.initial_state();
//   MotionResult pick = planner.plan_transit(state, "red_box", "top", {});
//   if (pick.ok()) { state.q = pick.q_final; state.held = ...; }
//
// Transit (pick-up): tool pose X_WG = X_WO * X_OG; several IK solutions; each must be clear,
// with a straight approach from the pre-grasp (backed off along -approach_G) on which only the
// fingers may come closer than the safety distance to the object. The roadmap connects the start
// to any pre-grasp. Transfer (put-down): the held object moves rigidly with the tool; it is
// lifted straight off its support, carried to above the place, lowered straight onto it
// (X_WO = X_WP, tool X_WP * X_OG), released, and the gripper retreats along its approach axis.
// Only the lift/lower motions may touch the supports, only the retreat the fingers; the object
// keeps the safety distance to everything else all the way.

#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "core/scene.h"
#include "planner/motion/cartesian_path.h"
#include "planner/motion/clearance_model.h"
#include "planner/motion/motion_types.h"
#include "planner/motion/path_shortcutter.h"
#include "planner/motion/roadmap.h"
#include "planner/motion/roadmap_connector.h"

namespace attache::motion {

class FactorCache;
class DynamicFactor;
class PathChecker;

struct PlannerOptions {
  RoadmapOptions roadmap;
  int initial_nodes = 600;  ///< roadmap size built before the first query
  ConnectorOptions connector;
  CartesianPathOptions cartesian;
  ShortcutOptions shortcut;  ///< seed is replaced by each query's seed
  /// Certified paths that needed the roadmap or the trees become part of the roadmap (vertices
  /// as nodes, segments as Free edges, also in the query's cached dynamic factors), so later
  /// queries between nearby ends find them already certified (Roadmap::add_certified_path).
  bool keep_paths = true;
  double lift_distance = 0.05;    ///< held object lifted / lowered this far along its z axis [m]
  double default_velocity = 1.0;  ///< for joints without a URDF limit [rad/s]
  double acceleration_per_velocity = 2.0;  ///< acceleration limit = this × velocity limit [1/s]
  /// With the initial roadmap, build the world's lazily built geometry too
  /// (ClearanceWorld::precompute; ~40 ms for the bundled scenes), so no query pays for it: cold,
  /// the first queries on a fresh world spent ~11 % of their instructions building hulls. Worth it
  /// for a planner that answers many queries; a short-lived one that touches little of the geometry
  /// may turn it off.
  bool precompute_geometry = true;
};

/// One planner per scene. Not thread-safe for concurrent queries: calls serialise on an internal
/// mutex (the roadmap and caches are shared state); each query runs on all cores internally
/// where it pays (roadmap growth). The scene and world are shared and must not change.
class MotionPlanner {
 public:
  MotionPlanner(std::shared_ptr<const Scene> scene, std::shared_ptr<const ClearanceWorld> world,
                PlannerOptions options = {});
  ~MotionPlanner();

  /// Builds the initial roadmap now (else the first query does). False if stopped by control.
  bool prepare(const PlanControl& control = {});

  /// The scene as loaded: q_initial, movables at their initial poses, hand empty.
  WorldState initial_state() const;

  /// Free motion to q_goal (the held object, if any, is carried along).
  MotionResult plan_to(const WorldState& state, const Eigen::VectorXd& q_goal,
                       const QueryOptions& options);
  /// Pick-up: reach `object` with `grasp`. Throws attache::Error (DataError) for unknown names
  /// or if the hand is not empty.
  MotionResult plan_transit(const WorldState& state, const std::string& object,
                            const std::string& grasp, const QueryOptions& options);
  /// Put-down: carry the held object to `place`. Throws attache::Error (DataError) for an
  /// unknown place or an empty hand.
  MotionResult plan_transfer(const WorldState& state, const std::string& place,
                             const QueryOptions& options);

  const Scene& scene() const { return *scene_; }
  const Roadmap& roadmap() const { return *roadmap_; }
  const PlannerOptions& options() const { return options_; }
  /// Live dynamic factors (movable poses, grasps) with cached verdicts.
  std::size_t cached_factors() const;

 private:
  struct QueryContext;
  struct GoalCandidate;
  /// Why an IK solution is not a goal candidate (or that it is one).
  enum class CandidateVerdict { Usable, NoStraightMotion, Blocked };
  struct CandidateCounts {
    int not_clear = 0, no_straight = 0, blocked = 0;
  };
  /// The usable goal candidates among `solutions` (nearest to the start first), at most
  /// QueryOptions::max_goal_candidates: each clear (validity) in goal_checker's groups, then
  /// `motions` builds and certifies its straight approach / lowering and retreat and fills the
  /// candidate. Stops early when ctx.control stops (the caller reports it); sets the
  /// goal_candidates statistic; `counts` receives why the others are not usable.
  std::vector<GoalCandidate> goal_candidates(
      QueryContext& ctx, const std::vector<Eigen::VectorXd>& solutions, PathChecker& goal_checker,
      const std::function<CandidateVerdict(const Eigen::VectorXd&, GoalCandidate&)>& motions,
      CandidateCounts& counts);
  void check_state(const WorldState& state) const;
  /// Prepares the roadmap within the query's control; false (status set) if stopped.
  bool begin(QueryContext& ctx);
  /// The initial roadmap (and precomputed geometry) within `control`; prepared_ unless stopped.
  void build_initial(const PlanControl& control);
  MotionResult end(QueryContext& ctx);
  /// Joint limits and clearance of the start in the given groups; false (status set) if not.
  bool start_ok(QueryContext& ctx, const Eigen::VectorXd& q,
                const std::vector<DynamicFactor*>& factors,
                const std::optional<Attachment>& attachment);
  Attachment held_attachment(const WorldState& state) const;
  /// Work units (configuration evaluations) used since the query began.
  std::uint64_t work_used(const QueryContext& ctx) const;
  std::vector<DynamicFactor*> main_factors(const WorldState& state, const Attachment* attachment);
  void finish(QueryContext& ctx, const Eigen::VectorXd& start,
              const std::vector<Eigen::VectorXd>& head,
              const std::vector<GoalCandidate>& candidates,
              const std::vector<DynamicFactor*>& factors);
  /// "link_3 and table are 4.2 mm apart (safety distance 10.0 mm)": the closest pair at q.
  std::string closest_pair(const Eigen::VectorXd& q, const std::vector<DynamicFactor*>& factors,
                           const std::optional<Attachment>& attachment);

  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const ClearanceWorld> world_;
  PlannerOptions options_;
  std::unique_ptr<Roadmap> roadmap_;
  std::unique_ptr<FactorCache> factors_;
  bool prepared_ = false;
  mutable std::mutex mutex_;
};

}  // namespace attache::motion
