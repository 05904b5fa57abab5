// Certified trees (planner/motion/tree_connector.h): a pick from under the dexterity scene's
// board, which a small roadmap does not connect, succeeds through them; every edge of the path
// they produce is clear under an independent dense FCL check (steps of at most 1 mm of robot
// motion, same safety distance); they are deterministic for a seed and off with 0 samples; they
// use only their share of a query's work budget, leaving the rest for roadmap growth; the goal
// tree of trees that do not connect is kept in the roadmap, certified. Lazy trees (long probed
// steps, the connecting path certified when the trees meet): a lazy edge that fails
// certification is cut and the trees go on, and a failed lazy goal tree reports as certified
// only the edges that were, and only those become Free edges of the roadmap.

#include <gtest/gtest.h>

#include <cmath>

#include "core/scene_loader.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/proximity_clearance_world.h"
#include "planner/motion/roadmap_connector.h"
#include "planner/motion/scene_bodies.h"
#include "planner/motion/tree_connector.h"
#include "tests/planner/motion/support/fcl_clearance_world.h"

namespace attache::motion {
namespace {

/// Too few nodes for a uniform roadmap to reach under the board.
constexpr int kTinyRoadmap = 30;
constexpr double kDenseStep = 1e-3;  ///< [m] robot motion between dense samples
constexpr double kRefereeSlack = 2 * testing::FclClearanceWorld::kSlack;

std::shared_ptr<const Scene> board_scene() {
  return std::make_shared<const Scene>(
      load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/dexterity_board.yaml"));
}

/// Every segment of path[begin..end] densely clear (robot vs. statics, self, and — unless
/// `movables` is false, for trees run on the static group alone — movables).
void expect_densely_clear(const Scene& scene, const std::vector<Eigen::VectorXd>& path,
                          std::size_t begin, std::size_t end, bool movables = true) {
  const testing::FclClearanceWorld fcl(scene);
  const MotionBounds bounds(*scene.robot);
  std::vector<BodyPair> pairs = moving_pairs(static_pairs(scene), bounds);
  for (int m = 0; movables && m < static_cast<int>(scene.movables.size()); ++m) {
    for (const BodyPair& p : movable_pairs(scene, m)) pairs.push_back(p);
  }
  const auto model = fcl.make_model(pairs, initial_geometry(scene));
  const auto query = model->new_query();
  const Eigen::VectorXd w = bounds.link_radii().colwise().maxCoeff().transpose();
  const double s = scene.options.safety_distance;
  for (std::size_t i = begin; i < end; ++i) {
    const Eigen::VectorXd dq = path[i + 1] - path[i];
    const int steps = std::max(1, static_cast<int>(std::ceil(w.dot(dq.cwiseAbs()) / kDenseStep)));
    for (int k = 0; k <= steps; ++k) {
      query->set_configuration(path[i] + dq * (static_cast<double>(k) / steps));
      ASSERT_TRUE(query->all_at_least(s - kRefereeSlack)) << "segment " << i << " step " << k;
    }
  }
}

MotionResult pick_under_board(MotionPlanner& planner) {
  QueryOptions q;
  q.time_budget = 120;
  q.max_new_nodes = 0;  // only what the tiny roadmap and the trees find
  return planner.plan_transit(planner.initial_state(), "cube_rear1", "side_0", q);
}

PlannerOptions tiny(bool trees) {
  PlannerOptions o;
  o.initial_nodes = kTinyRoadmap;
  if (!trees) o.connector.trees.max_samples = 0;
  return o;
}

TEST(TreeConnector, KeptPathServesTheSameQueryAgainWithoutTrees) {
  const auto scene = board_scene();
  for (const bool keep : {true, false}) {
    PlannerOptions o = tiny(true);
    o.keep_paths = keep;
    MotionPlanner planner(scene, make_proximity_clearance_world(scene), o);
    const MotionResult first = pick_under_board(planner);
    ASSERT_TRUE(first.ok()) << to_string(first.status) << ": " << first.message;
    EXPECT_GT(first.stats.tree_samples, 0);
    const int nodes = planner.roadmap().num_nodes();
    const MotionResult again = pick_under_board(planner);
    ASSERT_TRUE(again.ok()) << to_string(again.status) << ": " << again.message;
    if (!keep) {
      EXPECT_GT(again.stats.tree_samples, 0) << "without kept paths the trees run again";
      continue;
    }
    // The first path's vertices and certified segments are roadmap nodes and Free edges now
    // (static and in the movables' cached factors): the search finds them, no trees.
    EXPECT_GT(nodes, kTinyRoadmap + 2);
    EXPECT_EQ(again.stats.tree_samples, 0);
    EXPECT_LT(2 * again.stats.work, first.stats.work)
        << "first " << first.stats.work << ", again " << again.stats.work;
    expect_densely_clear(*scene, again.path, again.free_begin, again.free_end);
  }
}

TEST(TreeConnector, ReachUnderTheBoardThatATinyRoadmapMisses) {
  const auto scene = board_scene();
  MotionPlanner without(scene, make_proximity_clearance_world(scene), tiny(false));
  const MotionResult r0 = pick_under_board(without);
  EXPECT_EQ(r0.status, PlanStatus::NoPath) << r0.message;

  MotionPlanner with(scene, make_proximity_clearance_world(scene), tiny(true));
  const MotionResult r = pick_under_board(with);
  ASSERT_TRUE(r.ok()) << to_string(r.status) << ": " << r.message;
  EXPECT_GT(r.stats.tree_samples, 0);
  EXPECT_GT(r.stats.tree_nodes, 0);
  ASSERT_LT(r.free_begin, r.free_end);
  ASSERT_LT(r.free_end, r.path.size());
  EXPECT_LE((r.path.front() - scene->q_initial).norm(), 1e-12);
  expect_densely_clear(*scene, r.path, r.free_begin, r.free_end);
}

/// The free-space ends of a pick from under the board (what the trees are asked to connect).
std::pair<Eigen::VectorXd, Eigen::VectorXd> under_board_query(
    const std::shared_ptr<const Scene>& scene) {
  MotionPlanner planner(scene, make_proximity_clearance_world(scene), tiny(true));
  const MotionResult pick = pick_under_board(planner);
  EXPECT_TRUE(pick.ok()) << pick.message;
  return {pick.path[pick.free_begin], pick.path[pick.free_end]};
}

TEST(TreeConnector, SameSeedSamePathAndZeroSamplesDisables) {
  const auto scene = board_scene();
  const auto [start, goal] = under_board_query(scene);
  const auto world = make_proximity_clearance_world(scene);
  enum class Trees { Default, Lazy, Certified };
  for (const Trees kind : {Trees::Default, Trees::Lazy, Trees::Certified}) {
    SCOPED_TRACE(kind == Trees::Default ? "default (certified rounds, then lazy trees)"
                 : kind == Trees::Lazy  ? "lazy trees"
                                        : "certified trees");
    TreeOptions o;
    o.lazy = kind != Trees::Certified;
    if (kind != Trees::Default) o.certified_rounds = 0;  // the lazy trees themselves
    o.seed = 7;
    std::vector<std::vector<Eigen::VectorXd>> paths;
    for (int run = 0; run < 2; ++run) {
      Roadmap roadmap(*scene, *world, RoadmapOptions{});
      const TreeResult t = connect_with_trees(roadmap, {}, start, {goal}, o, PlanControl{});
      ASSERT_EQ(t.status, PlanStatus::Success);
      EXPECT_EQ(t.goal, 0);
      EXPECT_EQ(t.path.front(), start);
      EXPECT_EQ(t.path.back(), goal);
      // Lazy trees certify the connecting path's edges; certified ones certify as they grow
      // (the default: either, by whether its certified rounds connect).
      if (kind == Trees::Lazy) {
        EXPECT_GT(t.edges_certified, 0);
      } else if (kind == Trees::Certified) {
        EXPECT_EQ(t.edges_certified, 0);
      }
      paths.push_back(t.path);
    }
    EXPECT_EQ(paths[0], paths[1]);
    expect_densely_clear(*scene, paths[0], 0, paths[0].size() - 1, false);

    Roadmap roadmap(*scene, *world, RoadmapOptions{});
    o.max_samples = 0;
    const TreeResult off = connect_with_trees(roadmap, {}, start, {goal}, o, PlanControl{});
    EXPECT_EQ(off.status, PlanStatus::NoPath);
    EXPECT_EQ(off.samples, 0);
  }
}

/// Bounds of the start and goal the caller already resolved to the margin (the connector's
/// end checks) are taken for the roots: the same tree and path, densely clear, with fewer
/// configurations evaluated.
TEST(TreeConnector, KnownRootBoundsSpareTheRootEvaluations) {
  const auto scene = board_scene();
  const auto [start, goal] = under_board_query(scene);
  const auto world = make_proximity_clearance_world(scene);
  TreeOptions o;
  o.lazy = false;
  o.seed = 7;
  Roadmap plain(*scene, *world, RoadmapOptions{});
  const TreeResult without = connect_with_trees(plain, {}, start, {goal}, o, PlanControl{});
  ASSERT_EQ(without.status, PlanStatus::Success);

  Roadmap known(*scene, *world, RoadmapOptions{});
  PathChecker checker(known, {});
  GroupClearance c_start, c_goal;
  ASSERT_TRUE(checker.clearance(start, c_start));
  ASSERT_TRUE(checker.clearance(goal, c_goal));
  const std::uint64_t before = known.stats().certifier.configurations;
  TreeRootBounds roots;
  roots.start = &c_start;
  roots.goals = {&c_goal};
  const TreeResult with = connect_with_trees(known, {}, start, {goal}, o, PlanControl{}, &roots);
  ASSERT_EQ(with.status, PlanStatus::Success);
  EXPECT_EQ(with.path, without.path);
  EXPECT_EQ(with.nodes, without.nodes);
  EXPECT_LT(known.stats().certifier.configurations - before,
            plain.stats().certifier.configurations);
  expect_densely_clear(*scene, with.path, 0, with.path.size() - 1, false);
}

/// Without validity probes (a resolution longer than any step) lazy edges are only checked at
/// their new node, so many that pass are blocked in between: certification must reject them,
/// cut them from their trees and go on, and the path returned must still be clear everywhere.
/// A lazy tree that returned a probed but uncertified edge fails the dense check here.
TEST(TreeConnector, LazyEdgesThatFailCertificationAreCutAndTheTreesGoOn) {
  constexpr double kNoProbes = 100.0;  // [rad] longer than any step: no probe on any edge
  const auto scene = board_scene();
  const auto [start, goal] = under_board_query(scene);
  const auto world = make_proximity_clearance_world(scene);
  TreeOptions o;
  o.lazy = true;
  o.certified_rounds = 0;
  o.probe_resolution = kNoProbes;
  Roadmap roadmap(*scene, *world, RoadmapOptions{});
  const TreeResult t = connect_with_trees(roadmap, {}, start, {goal}, o, PlanControl{});
  ASSERT_EQ(t.status, PlanStatus::Success) << "rounds " << t.samples;
  EXPECT_GT(t.edges_rejected, 0) << "no edge failed certification: the test shows nothing";
  EXPECT_LT(t.edges_rejected, t.edges_certified);
  EXPECT_EQ(t.path.front(), start);
  EXPECT_EQ(t.path.back(), goal);
  expect_densely_clear(*scene, t.path, 0, t.path.size() - 1, false);
}

/// A rear cube's top grasp in the scene without the board: the trees do not reach it within a
/// small budget. With the whole budget they leave none for the roadmap (whose growth later
/// queries keep); with their default share the roadmap works on in the same query.
TEST(TreeConnector, TreesLeaveRoadmapGrowthTheRestOfTheWorkBudget) {
  constexpr std::uint64_t kSmallBudget = 2000;
  const auto scene = std::make_shared<const Scene>(
      load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/dexterity.yaml"));
  QueryOptions q;
  q.time_budget = 120;
  q.work_budget = kSmallBudget;
  const auto plan = [&](double fraction) {
    PlannerOptions o = tiny(true);
    o.connector.tree_work_fraction = fraction;
    MotionPlanner planner(scene, make_proximity_clearance_world(scene), o);
    return planner.plan_transit(planner.initial_state(), "cube_rear1", "top_3", q);
  };
  const MotionResult all = plan(1.0);
  ASSERT_FALSE(all.ok()) << "the trees reached the top grasp: pick another unreachable query";
  EXPECT_GT(all.stats.tree_samples, 0);
  EXPECT_EQ(all.stats.nodes_added, 0) << all.message;

  const MotionResult share = plan(ConnectorOptions{}.tree_work_fraction);
  EXPECT_GT(share.stats.tree_samples, 0);
  EXPECT_LT(share.stats.tree_samples, all.stats.tree_samples);
  // The rest went to the roadmap: its lazy search (on the candidates the trees interrupted) or
  // its growth; here (seed 1) the roadmap then finds the path the full-budget trees missed.
  EXPECT_TRUE(share.ok() || share.stats.nodes_added > 0) << share.message;
  EXPECT_LE(share.stats.work, kSmallBudget + kSmallBudget / 10);
}

/// When the trees do not connect, the goal tree (the part of a narrow pocket around the goal they
/// explored) becomes part of the roadmap: its nodes, linked to their nearest roadmap nodes, and
/// its segments as Free edges — which must be clear under the dense referee like any certified
/// edge. Without keep_goal_tree the roadmap gains only the start and goal nodes.
TEST(TreeConnector, GoalTreeOfTreesThatDoNotConnectIsKeptCertified) {
  constexpr int kFewRounds = 60;
  constexpr int kEdgesChecked = 40;  // dense checks are ~0.1 s each
  const auto scene = std::make_shared<const Scene>(
      load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/dexterity.yaml"));
  QueryOptions q;
  q.time_budget = 120;
  q.max_new_nodes = 0;
  for (const bool keep : {false, true}) {
    PlannerOptions o = tiny(true);
    // Certified trees keep every goal-tree edge (lazy ones only those certified on a connecting
    // path: LazyGoalTreeKeepsOnlyCertifiedEdges).
    o.connector.trees.lazy = false;
    o.connector.trees.max_samples = kFewRounds;
    o.connector.keep_goal_tree = keep;
    o.keep_paths = false;
    MotionPlanner planner(scene, make_proximity_clearance_world(scene), o);
    ASSERT_TRUE(planner.prepare());
    const int nodes = planner.roadmap().num_nodes();
    const int edges = planner.roadmap().num_edges();
    const MotionResult r = planner.plan_transit(planner.initial_state(), "cube_rear1", "top_3", q);
    ASSERT_EQ(r.stats.tree_samples, kFewRounds) << "the trees connected: pick a harder query";
    const int start_and_goals = 1 + q.max_goal_candidates;
    if (!keep) {
      EXPECT_LE(planner.roadmap().num_nodes(), nodes + start_and_goals);
      continue;
    }
    EXPECT_GT(planner.roadmap().num_nodes(), nodes + start_and_goals);
    int checked = 0;
    for (int e = edges; e < planner.roadmap().num_edges() && checked < kEdgesChecked; ++e) {
      const RoadmapEdge& edge = planner.roadmap().edge(e);
      if (edge.state != EdgeState::Free) continue;
      expect_densely_clear(
          *scene, {planner.roadmap().node(edge.a).q, planner.roadmap().node(edge.b).q}, 0, 1);
      ++checked;
    }
    EXPECT_GT(checked, 0);
  }
}

/// Lazy trees try `certified_rounds` of certified trees first: a query those connect within
/// that many rounds gets exactly the certified trees' path (no lazy edge certified); one round
/// fewer and fresh lazy trees take over, and their path is clear as well.
TEST(TreeConnector, CertifiedRoundsFirstThenFreshLazyTrees) {
  const auto scene = board_scene();
  const auto [start, goal] = under_board_query(scene);
  const auto world = make_proximity_clearance_world(scene);
  TreeOptions certified;
  certified.lazy = false;
  Roadmap r0(*scene, *world, RoadmapOptions{});
  const TreeResult c = connect_with_trees(r0, {}, start, {goal}, certified, PlanControl{});
  ASSERT_EQ(c.status, PlanStatus::Success);
  ASSERT_GT(c.samples, 1) << "connected in one round: the test shows nothing";

  TreeOptions o;
  o.lazy = true;
  o.certified_rounds = c.samples;
  Roadmap r1(*scene, *world, RoadmapOptions{});
  const TreeResult within = connect_with_trees(r1, {}, start, {goal}, o, PlanControl{});
  ASSERT_EQ(within.status, PlanStatus::Success);
  EXPECT_EQ(within.path, c.path);
  EXPECT_EQ(within.samples, c.samples);
  EXPECT_EQ(within.edges_certified, 0);

  o.certified_rounds = c.samples - 1;
  Roadmap r2(*scene, *world, RoadmapOptions{});
  const TreeResult after = connect_with_trees(r2, {}, start, {goal}, o, PlanControl{});
  ASSERT_EQ(after.status, PlanStatus::Success);
  EXPECT_GT(after.samples, o.certified_rounds);
  EXPECT_GT(after.edges_certified, 0) << "the lazy trees connected";
  EXPECT_EQ(after.path.front(), start);
  EXPECT_EQ(after.path.back(), goal);
  expect_densely_clear(*scene, after.path, 0, after.path.size() - 1, false);
}

/// The free-space ends of a rear cube's top grasp in the scene without the board (a goal in a
/// pocket): the planner's own start and goal.
std::pair<Eigen::VectorXd, Eigen::VectorXd> top_grasp_query(
    const std::shared_ptr<const Scene>& scene) {
  MotionPlanner planner(scene, make_proximity_clearance_world(scene), tiny(true));
  EXPECT_TRUE(planner.prepare());
  QueryOptions q;
  q.time_budget = 120;
  const MotionResult pick = planner.plan_transit(planner.initial_state(), "cube_rear1", "top_3", q);
  EXPECT_TRUE(pick.ok()) << pick.message;
  return {pick.path[pick.free_begin], pick.path[pick.free_end]};
}

/// Lazy trees on the top grasp that do not connect in a few rounds; coarse probes, so
/// connections whose edges fail certification happen (deterministic for the default seed). 300
/// rounds (150 before the trees were balanced: in 150 balanced rounds every goal-tree edge kept
/// had been certified, and the tests below need merely probed ones too).
constexpr int kFewLazyRounds = 300;
constexpr double kCoarseProbes = 1.0;  ///< [rad]

TreeOptions few_coarse_lazy_rounds() {
  TreeOptions o;
  o.lazy = true;
  o.certified_rounds = 0;
  o.lazy_max_samples = kFewLazyRounds;
  o.probe_resolution = kCoarseProbes;
  return o;
}

/// Lazy trees that do not connect: their goal tree comes back with every node valid, only the
/// edges certified on a connecting path (rejected ones cut, their subtrees left out) marked
/// certified, and those clear under the dense referee.
TEST(TreeConnector, LazyGoalTreeKeepsOnlyCertifiedEdges) {
  const auto scene = std::make_shared<const Scene>(
      load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/dexterity.yaml"));
  const auto [start, goal] = top_grasp_query(scene);
  const auto world = make_proximity_clearance_world(scene);
  Roadmap roadmap(*scene, *world, RoadmapOptions{});
  // The static group only (no factors): the dense check below leaves the movables out too.
  const TreeResult t =
      connect_with_trees(roadmap, {}, start, {goal}, few_coarse_lazy_rounds(), PlanControl{});
  ASSERT_EQ(t.status, PlanStatus::NoPath) << "the trees connected: pick fewer rounds";
  ASSERT_FALSE(t.goal_tree.empty());
  ASSERT_EQ(t.goal_tree.size(), t.goal_tree_parent.size());
  ASSERT_EQ(t.goal_tree.size(), t.goal_tree_certified.size());
  EXPECT_EQ(t.goal_tree.front(), goal);
  EXPECT_EQ(t.goal_tree_parent.front(), -1);
  int certified = 0, unchecked = 0;
  for (std::size_t i = 0; i < t.goal_tree.size(); ++i) {
    const int parent = t.goal_tree_parent[i];
    if (parent < 0) continue;
    ASSERT_LT(parent, static_cast<int>(i)) << "parents come first";
    if (!t.goal_tree_certified[i]) {
      ++unchecked;
      continue;
    }
    ++certified;
    expect_densely_clear(*scene, {t.goal_tree[parent], t.goal_tree[i]}, 0, 1, false);
  }
  EXPECT_GT(unchecked, 0) << "every goal-tree edge certified: the test shows nothing";
  EXPECT_GT(certified, 0) << "no goal-tree edge certified: the test shows nothing";
  EXPECT_LE(certified, t.edges_certified - t.edges_rejected);
}

/// Balanced lazy trees (TreeOptions::balance) on the top grasp, whose goal lies in a pocket: the
/// smaller goal tree explores nearly every round, so the start tree no longer fills free space
/// while the goal tree is stuck. Both connect with the static group alone; the balanced trees
/// add far fewer nodes, and their path is clear under the dense referee.
TEST(TreeConnector, BalancedLazyTreesLetTheGoalTreeInAPocketExplore) {
  const auto scene = std::make_shared<const Scene>(
      load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/dexterity.yaml"));
  const auto [start, goal] = top_grasp_query(scene);
  const auto world = make_proximity_clearance_world(scene);
  TreeOptions o;
  o.lazy = true;
  o.certified_rounds = 0;
  o.balance = false;
  Roadmap r0(*scene, *world, RoadmapOptions{});
  const TreeResult alternating = connect_with_trees(r0, {}, start, {goal}, o, PlanControl{});
  ASSERT_EQ(alternating.status, PlanStatus::Success) << "rounds " << alternating.samples;
  o.balance = true;
  Roadmap r1(*scene, *world, RoadmapOptions{});
  const TreeResult balanced = connect_with_trees(r1, {}, start, {goal}, o, PlanControl{});
  ASSERT_EQ(balanced.status, PlanStatus::Success) << "rounds " << balanced.samples;
  EXPECT_LT(2 * balanced.nodes, alternating.nodes)
      << "balanced " << balanced.nodes << " nodes in " << balanced.samples
      << " rounds, alternating " << alternating.nodes << " in " << alternating.samples;
  EXPECT_EQ(balanced.path.front(), start);
  EXPECT_EQ(balanced.path.back(), goal);
  expect_densely_clear(*scene, balanced.path, 0, balanced.path.size() - 1, false);
}

/// Roadmap node at exactly q, or -1.
int node_at(const Roadmap& roadmap, const Eigen::VectorXd& q) {
  const std::vector<int> nearest = roadmap.nearest(q, 1);
  return !nearest.empty() && roadmap.node(nearest[0]).q == q ? nearest[0] : -1;
}

/// The connector keeps such a lazy goal tree in the roadmap with Free edges for the certified
/// segments only: a merely probed segment stays out (not Free), and every Free edge the query
/// added is clear under the dense referee. The goal tree is the one the same trees grow on a
/// fresh roadmap (deterministic; checked by finding its certified segments as Free edges).
TEST(TreeConnector, ConnectorKeepsOnlyTheCertifiedEdgesOfALazyGoalTree) {
  const auto scene = std::make_shared<const Scene>(
      load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/dexterity.yaml"));
  const auto [start, goal] = top_grasp_query(scene);
  const auto world = make_proximity_clearance_world(scene);
  ConnectorOptions o;
  o.max_new_nodes = 0;  // only the roadmap, the trees and the kept goal tree
  o.keep_goal_tree = true;
  o.trees = few_coarse_lazy_rounds();
  Roadmap bare(*scene, *world, RoadmapOptions{});
  const TreeResult t = connect_with_trees(bare, {}, start, {goal}, o.trees, PlanControl{});
  ASSERT_EQ(t.status, PlanStatus::NoPath);

  Roadmap roadmap(*scene, *world, RoadmapOptions{});
  roadmap.grow(kTinyRoadmap, PlanControl{});
  const int edges = roadmap.num_edges();
  MotionStats stats;
  const ConnectResult r =
      connect_through_roadmap(roadmap, {}, start, {goal}, o, PlanControl{}, stats);
  ASSERT_EQ(stats.tree_samples, kFewLazyRounds) << "the trees connected: " << r.message;
  const auto free_between = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const int na = node_at(roadmap, a), nb = node_at(roadmap, b);
    for (int e = edges; na >= 0 && nb >= 0 && e < roadmap.num_edges(); ++e) {
      const RoadmapEdge& edge = roadmap.edge(e);
      if ((edge.a == na && edge.b == nb) || (edge.a == nb && edge.b == na))
        return edge.state == EdgeState::Free;
    }
    return false;
  };
  int kept = 0, left_out = 0;
  for (std::size_t i = 0; i < t.goal_tree.size(); ++i) {
    const int parent = t.goal_tree_parent[i];
    if (parent < 0) continue;
    const bool free = free_between(t.goal_tree[parent], t.goal_tree[i]);
    if (t.goal_tree_certified[i]) {
      EXPECT_TRUE(free) << "certified goal-tree segment " << i << " not kept Free";
      ++kept;
    } else {
      EXPECT_FALSE(free) << "probed goal-tree segment " << i << " kept as a Free edge";
      ++left_out;
    }
  }
  EXPECT_GT(kept, 0);
  EXPECT_GT(left_out, 0);
  int checked = 0;
  for (int e = edges; e < roadmap.num_edges(); ++e) {
    const RoadmapEdge& edge = roadmap.edge(e);
    if (edge.state != EdgeState::Free) continue;
    expect_densely_clear(*scene, {roadmap.node(edge.a).q, roadmap.node(edge.b).q}, 0, 1, false);
    ++checked;
  }
  EXPECT_GE(checked, kept);
}

}  // namespace
}  // namespace attache::motion
