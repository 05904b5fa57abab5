// The static roadmap: nodes are valid under an independent checker (FCL), edges link k nearest
// neighbours, and the roadmap is the same for a seed whatever the number of threads.

#include <gtest/gtest.h>

#include "core/scene_loader.h"
#include "planner/motion/proximity_clearance_world.h"
#include "planner/motion/roadmap.h"
#include "planner/motion/roadmap_connector.h"
#include "planner/motion/scene_bodies.h"
#include "tests/planner/motion/support/fcl_clearance_world.h"

namespace attache::motion {
namespace {

constexpr int kNodes = 120;

Scene dexterity() {
  return load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/dexterity_board.yaml");
}

TEST(Roadmap, NodesAreClearUnderFclAndEdgesJoinNeighbours) {
  const Scene scene = dexterity();
  const ProximityClearanceWorld world(scene);
  RoadmapOptions options;
  Roadmap roadmap(scene, world, options);
  ASSERT_EQ(roadmap.grow(kNodes, {}), kNodes);
  ASSERT_EQ(roadmap.num_nodes(), kNodes);
  testing::FclClearanceWorld fcl(scene);
  const auto model =
      fcl.make_model(moving_pairs(static_pairs(scene), roadmap.bounds()), initial_geometry(scene));
  const auto query = model->new_query();
  for (int i = 0; i < roadmap.num_nodes(); ++i) {
    query->set_configuration(roadmap.node(i).q);
    EXPECT_TRUE(query->all_at_least(scene.options.safety_distance)) << "node " << i;
    EXPECT_LE(static_cast<int>(roadmap.node(i).adjacent.size()), roadmap.num_nodes() - 1);
  }
  EXPECT_GT(roadmap.num_edges(), kNodes);
  // Lazily certified edges keep their verdict.
  int free = 0;
  for (int e = 0; e < 40; ++e) free += roadmap.certify_edge(e) == EdgeState::Free;
  for (int e = 0; e < 40; ++e) EXPECT_NE(roadmap.edge(e).state, EdgeState::Unknown);
  EXPECT_GT(free, 0);
  EXPECT_GT(roadmap.stats().samples, roadmap.stats().valid_samples);  // some samples rejected
}

TEST(Roadmap, SameSeedSameRoadmapOnAnyNumberOfThreads) {
  const Scene scene = dexterity();
  const ProximityClearanceWorld world(scene);
  RoadmapOptions one, two;
  one.threads = 1;
  two.threads = 2;
  Roadmap a(scene, world, one), b(scene, world, two);
  a.grow(kNodes / 2, {});
  b.grow(kNodes / 2, {});
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  ASSERT_EQ(a.num_edges(), b.num_edges());
  for (int i = 0; i < a.num_nodes(); ++i) EXPECT_EQ(a.node(i).q, b.node(i).q);
  for (int e = 0; e < a.num_edges(); ++e) {
    EXPECT_EQ(a.edge(e).a, b.edge(e).a);
    EXPECT_EQ(a.edge(e).b, b.edge(e).b);
  }
}

TEST(Roadmap, LazyNodeBoundsKeepTheNodesAndTheEdgeVerdicts) {
  const Scene scene = dexterity();
  const ProximityClearanceWorld world(scene);
  RoadmapOptions lazy, eager;
  lazy.lazy_node_bounds = true;
  lazy.probe_before_resolving = false;  // else an edge a probe blocks leaves its ends unresolved
  eager.lazy_node_bounds = false;
  Roadmap a(scene, world, lazy), b(scene, world, eager);
  a.grow(kNodes / 2, {});
  b.grow(kNodes / 2, {});
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  for (int i = 0; i < a.num_nodes(); ++i) {
    EXPECT_EQ(a.node(i).q, b.node(i).q);
    EXPECT_FALSE(a.node(i).resolved);
    EXPECT_TRUE(b.node(i).resolved);
  }
  constexpr int kEdges = 40;
  for (int e = 0; e < kEdges; ++e) {
    EXPECT_EQ(a.certify_edge(e), b.certify_edge(e)) << "edge " << e;
    EXPECT_TRUE(a.node(a.edge(e).a).resolved);
    EXPECT_TRUE(a.node(a.edge(e).b).resolved);
  }
}

/// Validity probes at an edge's midpoint and quarter points before its ends are resolved: the
/// same verdict for every edge as certifying it outright, some edges proven blocked by a probe
/// alone, and fewer node resolutions (ends of edges that only a probe saw stay unresolved).
TEST(Roadmap, ProbesBeforeResolvingKeepTheEdgeVerdictsAndResolveFewerNodes) {
  const Scene scene = dexterity();
  const ProximityClearanceWorld world(scene);
  RoadmapOptions probing, plain;
  probing.probe_before_resolving = true;
  plain.probe_before_resolving = false;
  Roadmap a(scene, world, probing), b(scene, world, plain);
  a.grow(kNodes / 2, {});
  b.grow(kNodes / 2, {});
  ASSERT_EQ(a.num_edges(), b.num_edges());
  // Edges spread over the roadmap, so that few of them share an end.
  constexpr int kEdges = 60;
  const int stride = a.num_edges() / kEdges;
  ASSERT_GE(stride, 1);
  int blocked = 0;
  for (int e = 0; e < a.num_edges(); e += stride) {
    const EdgeState s = b.certify_edge(e);
    EXPECT_EQ(a.certify_edge(e), s) << "edge " << e;
    blocked += s == EdgeState::Blocked;
  }
  ASSERT_GT(blocked, 0);
  EXPECT_GT(a.stats().edges_probed_blocked, 0u);
  EXPECT_LE(a.stats().edges_probed_blocked, a.stats().edges_blocked);
  EXPECT_EQ(b.stats().edges_probed_blocked, 0u);
  const auto resolved = [](const Roadmap& r) {
    int n = 0;
    for (int i = 0; i < r.num_nodes(); ++i) n += r.node(i).resolved;
    return n;
  };
  EXPECT_LT(resolved(a), resolved(b));
}

/// A candidate path's edges are certified alternately from both ends, except that edges at
/// nodes with known blocked edges come first (a goal in a pocket rejects candidates there).
TEST(Roadmap, ValidationOrderPutsEdgesAtNodesWithBlockedEdgesFirst) {
  const Scene scene = dexterity();
  const ProximityClearanceWorld world(scene);
  Roadmap roadmap(scene, world, RoadmapOptions{});
  roadmap.grow(kNodes / 2, {});
  const auto blocked_at = [&roadmap](int n) {
    int count = 0;
    for (const auto& [m, e] : roadmap.node(n).adjacent)
      count += roadmap.edge(e).state == EdgeState::Blocked;
    return count;
  };
  const auto clean = [&](int e) {
    return blocked_at(roadmap.edge(e).a) == 0 && blocked_at(roadmap.edge(e).b) == 0;
  };
  // Three edges, none at a node with a blocked edge: plain alternation.
  std::vector<int> path;
  for (int e = 0; e < roadmap.num_edges() && path.size() < 3; ++e) {
    if (clean(e)) path.push_back(e);
  }
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(validation_order(roadmap, {}, path), (std::vector<int>{path[0], path[2], path[1]}));
  // Certify edges until one is blocked, then put an edge at its node in the middle.
  int blocked = -1;
  for (int e = 0; e < roadmap.num_edges() && blocked < 0; ++e) {
    if (roadmap.certify_edge(e) == EdgeState::Blocked) blocked = e;
  }
  ASSERT_GE(blocked, 0);
  const int x = roadmap.edge(blocked).a;
  int at_x = -1;
  for (const auto& [m, e] : roadmap.node(x).adjacent) {
    if (e != blocked) at_x = e;
  }
  ASSERT_GE(at_x, 0);
  std::vector<int> ends;
  for (int e = 0; e < roadmap.num_edges() && ends.size() < 2; ++e) {
    if (e != at_x && clean(e)) ends.push_back(e);
  }
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(validation_order(roadmap, {}, {ends[0], at_x, ends[1]}),
            (std::vector<int>{at_x, ends[0], ends[1]}));
}

}  // namespace
}  // namespace attache::motion
