#pragma once
// Bidirectional tree search (RRT-Connect, Kuffner & LaValle 2000) with certified edges, for the
// queries a lazily checked roadmap answers badly: an end in a narrow passage the uniform samples
// rarely reach (a cube picked from under the dexterity scene's board), or a held object that
// blocks most roadmap edges (a rear cube carried across the robot). The trees grow from the
// start and from every goal and only through configurations and edges certified in every
// geometry group of the query (static and dynamic), so every edge they return is as exact as a
// roadmap edge: no sampling resolution. Deterministic for a seed; the work it does is counted by
// the certifiers it uses, so a query's work budget bounds it.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planner/motion/dynamic_factor.h"
#include "planner/motion/motion_types.h"
#include "planner/motion/roadmap.h"

namespace attache::motion {

struct TreeOptions {
  /// Random samples (extend + connect rounds); 0 disables the trees. 600 (was 1 500): since the
  /// goal tree of trees that fail is kept for the lazy search (ConnectorOptions::keep_goal_tree),
  /// the long tail of rounds rarely pays — rear-cube top grasps without the board, 3 seeds:
  /// 0.6–2.5 s CPU with 600 against 1.2–3.9 s with 1 500, the same 9/9; side grasps under the
  /// board (which need up to ~500 rounds) as fast (bench_motion, 2026-12-17).
  int max_samples = 600;
  /// Longest straight extension [rad, joint-space Euclidean]. Longer steps need fewer nodes but
  /// more bisection per edge; node bounds are resolved for steps of this length.
  double step = 0.3;
  std::uint64_t seed = 1;
};

struct TreeResult {
  PlanStatus status = PlanStatus::NoPath;  ///< Success, NoPath, or a stop status
  std::vector<Eigen::VectorXd> path;       ///< start .. goals[goal], certified
  int goal = -1;                           ///< index into the goal list
  int samples = 0;                         ///< rounds used
  int nodes = 0;                           ///< tree nodes added (both trees)
  /// When the trees did not connect: the goal tree (every node certified clear and every
  /// node-parent segment certified free in every group), node 0.. in insertion order, for the
  /// caller to keep (parent[0] = -1; roots have parent -1).
  std::vector<Eigen::VectorXd> goal_tree;
  std::vector<int> goal_tree_parent;
};

/// Not thread-safe; borrows the roadmap (static group) and the factors for the call. Start and
/// goals must be valid in every group (else they are skipped / NoPath).
TreeResult connect_with_trees(Roadmap& roadmap, const std::vector<DynamicFactor*>& factors,
                              const Eigen::VectorXd& start,
                              const std::vector<Eigen::VectorXd>& goals, const TreeOptions& options,
                              const PlanControl& control);

}  // namespace attache::motion
