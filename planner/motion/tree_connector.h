#pragma once
// Bidirectional tree search (RRT-Connect, Kuffner & LaValle 2000) for the queries a lazily
// checked roadmap answers badly: an end in a narrow passage the uniform samples rarely reach (a
// cube picked from under the dexterity scene's board, a rear cube's top grasp without it), or a
// held object that blocks most roadmap edges (a rear cube carried across the robot). The trees
// grow from the start and from every goal. Every edge of a returned path is certified in every
// geometry group of the query (static and dynamic), exactly as a roadmap edge is: no sampling
// resolution. Deterministic for a seed; the work is counted by the certifiers it uses, so a
// query's work budget bounds it.
//
// Two ways to grow (TreeOptions::lazy):
//  * certified (the former default): every new node's bounds are resolved and every edge is
//    certified when it is added, so the trees hold only proven edges; steps must stay short
//    (0.3 rad), since certifying a long edge near obstacles bisects it deeply.
//  * lazy: long steps, as OMPL's RRTConnect takes; a new node is only checked valid (every pair
//    > s) and its edge only probed for validity at a joint-space resolution (midpoint, quarters,
//    ... — a filter, never a verdict). When the trees meet, the connecting path's edges are
//    certified exactly; an edge that fails is cut from its tree with the subtree behind it and
//    the rounds go on. Verdicts are cached per tree edge, so an edge is certified at most once.
//    The smaller lazy tree explores (TreeOptions::balance): a goal in a narrow pocket gets the
//    exploration rounds it needs to leave it, instead of a start tree filling free space.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planner/motion/dynamic_factor.h"
#include "planner/motion/motion_types.h"
#include "planner/motion/path_checker.h"
#include "planner/motion/roadmap.h"

namespace attache::motion {

struct TreeOptions {
  /// Rounds (a random sample, an extension and a connect) of the certified trees; 0 disables
  /// the trees, lazy ones too. 600 (was 1 500): since the
  /// goal tree of trees that fail is kept for the lazy search (ConnectorOptions::keep_goal_tree),
  /// the long tail of rounds rarely pays — rear-cube top grasps without the board, 3 seeds:
  /// 0.6–2.5 s CPU with 600 against 1.2–3.9 s with 1 500, the same 9/9; side grasps under the
  /// board (which need up to ~500 rounds) as fast (bench_motion, 2026-12-17).
  int max_samples = 600;
  /// Longest straight extension of the certified trees [rad, joint-space Euclidean]. Longer
  /// steps need fewer nodes but more bisection per edge; node bounds are resolved for steps of
  /// this length. Must be positive and finite (asserted; release builds run no trees else).
  double step = 0.3;
  /// Lazy trees (see the file comment): long steps checked by validity probes only, the path
  /// certified when the trees meet.
  bool lazy = true;
  /// Rounds of the lazy trees.
  int lazy_max_samples = 4000;
  /// Lazy trees: the tree with fewer nodes (not cut off) explores toward the round's random
  /// sample, the other connects to the new node; equal trees alternate (balanced bidirectional
  /// search, Kuffner & LaValle 2000; LaValle, Planning Algorithms §5.5.4). Off: they alternate
  /// every round. A goal in a narrow pocket (a rear cube's top grasp in the dexterity scene:
  /// ~97 % of 0.3 rad steps from it end in collision) leaves its tree at a few nodes while the
  /// start tree fills free space the roadmap covers already; the pocket is escaped by the goal
  /// tree's own explorations (in the bench's logs nearly every goal-tree node of those queries
  /// came from a goal-tree exploration round, not from a connect toward the start tree), which
  /// balancing gives nearly every round.
  bool balance = true;
  /// Lazy trees: rounds of certified trees (`step`, `max_samples` = this) tried first; fresh
  /// lazy trees only if those do not connect. Easy queries connect in a few certified rounds on
  /// short, cheaply certified edges, where a lazy path's long first step is a detour to certify
  /// and shortcut (bench_motion, tables rows: 0.010-0.015 s with lazy trees alone, 0.008-0.010 s
  /// certified or with these rounds first; the rear top grasps pay ~20 ms for them).
  int certified_rounds = 20;
  /// Longest extension of the lazy trees [rad]. A query's lazy step is 3/4 of the distance from
  /// its start to the nearest goal (longer first steps only make detours), but never below
  /// `step` nor above this.
  double lazy_step = 2.797;
  /// Largest joint-space distance between validity probes on a lazy edge [rad]: an edge of
  /// length L gets 2^k - 1 probes in bisection order, the smallest k with L / 2^k <= this, k at
  /// most 16 (so a tiny or non-positive value, asserted against, stays bounded).
  double probe_resolution = 0.45;
  std::uint64_t seed = 1;
};

struct TreeResult {
  PlanStatus status = PlanStatus::NoPath;  ///< Success, NoPath, or a stop status
  std::vector<Eigen::VectorXd> path;       ///< start .. goals[goal], certified
  int goal = -1;                           ///< index into the goal list
  int samples = 0;                         ///< rounds used
  int nodes = 0;                           ///< tree nodes added (both trees)
  int edges_certified = 0;                 ///< lazy trees: edges certified when the trees met
  int edges_rejected = 0;                  ///< of those: not certified free (cut from their tree)
  /// When the trees did not connect: the goal tree, node 0.. in insertion order, for the caller
  /// to keep (parent[0] = -1; roots have parent -1). Every node is valid in every group; the
  /// segment to its parent is certified free in every group where goal_tree_certified[i] is
  /// set (always for the certified trees; for the lazy trees only edges certified on a
  /// connecting path — the others are only probed and must not be taken for free). Nodes cut
  /// off behind a rejected edge are left out.
  std::vector<Eigen::VectorXd> goal_tree;
  std::vector<int> goal_tree_parent;
  std::vector<char> goal_tree_certified;
};

/// Bounds of the start and goals the caller has already computed with PathChecker::clearance
/// (each group's margin): the trees take them for their roots instead of evaluating the roots
/// again. Pointers parallel to the start and the goal list; they must outlive the call.
struct TreeRootBounds {
  const GroupClearance* start = nullptr;
  std::vector<const GroupClearance*> goals;
};

/// Not thread-safe; borrows the roadmap (static group) and the factors for the call. Start and
/// goals must be valid in every group (else they are skipped / NoPath). `roots`: optional
/// bounds of start and goals (then taken as valid).
TreeResult connect_with_trees(Roadmap& roadmap, const std::vector<DynamicFactor*>& factors,
                              const Eigen::VectorXd& start,
                              const std::vector<Eigen::VectorXd>& goals, const TreeOptions& options,
                              const PlanControl& control, const TreeRootBounds* roots = nullptr);

}  // namespace attache::motion
