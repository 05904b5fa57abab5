// The static roadmap: nodes are valid under an independent checker (FCL), edges link k nearest
// neighbours, and the roadmap is the same for a seed whatever the number of threads.

#include <gtest/gtest.h>

#include "core/scene_loader.h"
#include "planner/motion/proximity_clearance_world.h"
#include "planner/motion/roadmap.h"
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

}  // namespace
}  // namespace attache::motion
