// PathChecker::probe: validity probes of a segment in bisection order, the filter that direct
// segments (roadmap_connector.cpp) and lazy tree edges (tree_connector.cpp) pass before they are
// certified. It never rejects a segment certify() proves free, rejects segments through
// obstacles, and stops at the first point that is not valid.

#include <gtest/gtest.h>

#include <string>

#include "core/scene_loader.h"
#include "planner/motion/path_checker.h"
#include "planner/motion/proximity_clearance_world.h"
#include "planner/motion/roadmap.h"

namespace attache::motion {
namespace {

Scene load(const std::string& name) {
  return load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + name + ".yaml");
}

std::uint64_t evaluations(const Roadmap& roadmap) {
  return roadmap.stats().certifier.configurations;
}

TEST(PathChecker, ProbesInBisectionOrderDownToTheResolution) {
  const Scene scene = load("tables");
  const ProximityClearanceWorld world(scene);
  Roadmap roadmap(scene, world, RoadmapOptions{});
  PathChecker checker(roadmap, {});
  // A short move of one joint from the initial configuration, in free space.
  const Eigen::VectorXd a = scene.q_initial;
  Eigen::VectorXd b = a;
  b[0] += 0.8;
  ASSERT_TRUE(checker.certify_path({a, b})) << "the test segment must be free";
  // Pieces of 0.8 / 8 = 0.1 are not longer than the resolution: midpoint, quarters, eighths.
  std::uint64_t before = evaluations(roadmap);
  EXPECT_TRUE(checker.probe(a, b, 0.1, 6));
  EXPECT_EQ(evaluations(roadmap) - before, 7u);
  // The depth caps the probes.
  before = evaluations(roadmap);
  EXPECT_TRUE(checker.probe(a, b, 0.001, 2));
  EXPECT_EQ(evaluations(roadmap) - before, 3u);
  // No probe at all for a segment as short as the resolution.
  before = evaluations(roadmap);
  EXPECT_TRUE(checker.probe(a, b, 0.8, 6));
  EXPECT_EQ(evaluations(roadmap) - before, 0u);
}

TEST(PathChecker, ProbesKeepEveryFreeEdgeAndRejectBlockedOnes) {
  // Cluttered: many roadmap edges are blocked.
  const Scene scene = load("dexterity_board");
  const ProximityClearanceWorld world(scene);
  Roadmap roadmap(scene, world, RoadmapOptions{});
  ASSERT_EQ(roadmap.grow(60, {}), 60);
  PathChecker checker(roadmap, {});
  constexpr double kResolution = 0.1;
  constexpr int kDepth = 6;
  constexpr int kMaxProbes = (1 << kDepth) - 1;
  int free = 0, blocked = 0, rejected = 0;
  for (int e = 0; e < roadmap.num_edges() && e < 120; ++e) {
    const RoadmapEdge& edge = roadmap.edge(e);
    const EdgeState state = roadmap.certify_edge(e);
    const Eigen::VectorXd& a = roadmap.node(edge.a).q;
    const Eigen::VectorXd& b = roadmap.node(edge.b).q;
    const std::uint64_t before = evaluations(roadmap);
    const bool passed = checker.probe(a, b, kResolution, kDepth);
    const std::uint64_t probes = evaluations(roadmap) - before;
    EXPECT_LE(probes, static_cast<std::uint64_t>(kMaxProbes));
    if (state == EdgeState::Free) {
      ++free;
      EXPECT_TRUE(passed) << "edge " << e << " is certified free";
    } else {
      ++blocked;
      rejected += passed ? 0 : 1;
    }
  }
  ASSERT_GT(free, 0);
  ASSERT_GT(blocked, 0);
  // Most blocked edges of a roadmap pass through an obstacle somewhere along them.
  ASSERT_GE(blocked, 10);
  EXPECT_GT(rejected, blocked / 2) << rejected << " of " << blocked << " blocked edges rejected";
}

}  // namespace
}  // namespace attache::motion
