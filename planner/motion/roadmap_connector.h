#pragma once
// One query through the reusable roadmap: certify the start and the goals against every
// geometry group, try the direct segment, then insert start and goals and run lazy A* — search
// on what is known, check the dynamic groups (and still-unknown static edges) only on the edges
// of the candidate path, drop what fails, search again; grow the roadmap when it connects no
// goal, up to the query's node budget.

#include <Eigen/Core>
#include <vector>

#include "planner/motion/dynamic_factor.h"
#include "planner/motion/motion_types.h"
#include "planner/motion/roadmap.h"
#include "planner/motion/tree_connector.h"

namespace attache::motion {

struct ConnectorOptions {
  int growth_batch = 200;  ///< nodes per growth step
  /// Certify every new static edge right after growing (all cores). Off (default): edges are
  /// certified lazily, only when a search puts them on a candidate path — in cluttered scenes
  /// most roadmap edges are never used, and certifying all of them costs ~20x the sampling.
  bool eager_edges = false;
  int max_new_nodes = 3000;  ///< per query
  /// Neighbours the start and goal nodes are linked to (roadmap nodes get
  /// RoadmapOptions::neighbours): their edges are checked lazily, so more candidates cost
  /// nothing until used, and an end in a cluttered spot needs them.
  int endpoint_neighbours = 20;
  /// Certified bidirectional trees (tree_connector.h), tried once per query when the roadmap
  /// connects no goal or its lazy search has dropped `searches_before_trees` candidate paths,
  /// before the roadmap grows (uniform growth rarely reaches a narrow passage; a held object that
  /// blocks most roadmap edges makes the lazy search drop them one at a time). The seed is
  /// replaced by each query's seed; trees.max_samples = 0 disables them.
  TreeOptions trees;
  /// 1: after the first candidate path the lazy checks reject (integrated tables/dexterity
  /// runs, 2026-12-16: 8 cost 1.5-2x the geometry CPU of 0-2).
  int searches_before_trees = 1;
  /// When the trees do not connect, the goal tree's nodes and certified segments are added to
  /// the roadmap (static edges Free, the query's dynamic factors told the same): a goal in a
  /// narrow pocket (a rear cube's top grasp) then has the whole explored pocket as entry points
  /// for the lazy search, instead of only the goal's own `endpoint_neighbours` edges.
  bool keep_goal_tree = true;
  /// Share of the query's work budget the trees may use (0 < f <= 1; the rest is left for
  /// roadmap growth). Tree nodes are thrown away after the query, roadmap growth is kept for
  /// every later query: a goal no tree reaches (a rear cube's top grasp without the board) must
  /// not spend the whole budget there, else the roadmap never grows and each retry of that pick
  /// starts from zero (dexterity-11 without the board, 2026-12-16, 10 seeds: 1.0 -> 0/10 in
  /// 60 s; 0.5 -> 10/10, CPU median 15 s; 0.25 as fast there but 8-10 s on some board runs).
  double tree_work_fraction = 0.5;
  /// The query's work budget (configuration evaluations; 0: none); set per query by the planner.
  std::uint64_t work_budget = 0;
};

struct ConnectResult {
  PlanStatus status = PlanStatus::NoPath;
  std::vector<Eigen::VectorXd> path;  ///< start .. goals[goal]
  int goal = -1;                      ///< index into the goal list
  std::string message;
};

/// The order in which a candidate path's edges are certified: alternately from both ends
/// (blocked edges cluster near the objects at the start and the goal), and before all of them,
/// stably, the edges at nodes with more edges already known blocked (statically or in a
/// factor). A goal in a pocket (a rear cube's top grasp in the dexterity scene) makes the lazy
/// search reject dozens of candidates there; each one used to certify free edges on the start
/// side first (856 -> 744 edges certified, 290 -> 190 of them free, bench_motion dexterity
/// transit, 3 seeds, 2026-12-17). Thread-safe for a const roadmap.
std::vector<int> validation_order(const Roadmap& roadmap,
                                  const std::vector<DynamicFactor*>& factors,
                                  const std::vector<int>& path_edges);

/// Not thread-safe; borrows the roadmap and factors for the call. `factors` are the dynamic
/// groups every configuration and edge of the path must satisfy.
ConnectResult connect_through_roadmap(Roadmap& roadmap, const std::vector<DynamicFactor*>& factors,
                                      const Eigen::VectorXd& start,
                                      const std::vector<Eigen::VectorXd>& goals,
                                      const ConnectorOptions& options, const PlanControl& control,
                                      MotionStats& stats);

}  // namespace attache::motion
