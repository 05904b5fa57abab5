// The static roadmap: nodes are valid under an independent checker (FCL), edges link k nearest
// neighbours, and the roadmap is the same for a seed whatever the number of threads.

#include <gtest/gtest.h>

#include <algorithm>

#include "core/robot_model.h"
#include "core/scene_loader.h"
#include "planner/motion/proximity_clearance_world.h"
#include "planner/motion/roadmap.h"
#include "planner/motion/roadmap_connector.h"
#include "planner/motion/scene_bodies.h"
#include "tests/planner/motion/support/fcl_clearance_world.h"
#include "tests/planner/motion/support/static_certifier.h"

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

/// Every pair at a fixed distance whatever q (so any motion bound holds), pair 0 at `near`, the
/// others far. Bounds are exact, except that questions near the safety distance s (want below
/// s + 2 tolerance: validity checks) get the loosest answer the contract allows,
/// η = min(d, want) - looseness · tolerance. closer_than is exact when `proofs` is set, else it
/// proves nothing (the interface's default).
class FixedDistanceWorld : public ClearanceWorld {
 public:
  static constexpr double kTolerance = 1e-4;
  static constexpr double kFar = 1.0;
  FixedDistanceWorld(double safety, double near, double looseness = 1.0, bool proofs = true)
      : safety_(safety), near_(near), looseness_(looseness), proofs_(proofs) {}

  std::unique_ptr<ClearanceModel> make_model(std::vector<BodyPair> pairs,
                                             const GeometryState&) const override {
    return std::make_unique<Model>(*this, std::move(pairs));
  }

 private:
  class Model : public ClearanceModel {
   public:
    Model(const FixedDistanceWorld& w, std::vector<BodyPair> pairs)
        : world_(w), pairs_(std::move(pairs)) {}
    std::size_t num_pairs() const override { return pairs_.size(); }
    const BodyPair& pair(std::size_t i) const override { return pairs_[i]; }
    std::unique_ptr<ClearanceQuery> new_query() const override {
      return std::make_unique<Query>(world_);
    }

   private:
    const FixedDistanceWorld& world_;
    std::vector<BodyPair> pairs_;
  };

  class Query : public ClearanceQuery {
   public:
    explicit Query(const FixedDistanceWorld& w) : world_(w) {}
    void set_configuration(const Eigen::VectorXd&) override {}
    double lower_bound(std::size_t i, double want) override {
      const double bound = std::min(distance(i), want);
      if (want >= world_.safety_ + 2 * kTolerance) return bound;
      return std::max(0.0, bound - world_.looseness_ * kTolerance);
    }
    bool closer_than(std::size_t i, double d) override { return world_.proofs_ && distance(i) < d; }
    bool all_at_least(double d) override { return world_.near_ >= d && kFar >= d; }
    double tolerance() const override { return kTolerance; }

   private:
    double distance(std::size_t i) const { return i == 0 ? world_.near_ : kFar; }
    const FixedDistanceWorld& world_;
  };

  double safety_, near_, looseness_;
  bool proofs_;
};

/// proves_invalid() is a proof of a distance <= s, not "not proven farther than s" (the
/// validity check): at a distance in (s, s + tolerance] the validity check may fail, the proof
/// must not; at a distance below s it must be found, by the bound or by closer_than.
TEST(Roadmap, ProvesInvalidOnlyOnAProofOfTheSafetyDistance) {
  const Scene scene = dexterity();
  const MotionBounds bounds(*scene.robot);
  const double s = scene.options.safety_distance;
  constexpr double kTol = FixedDistanceWorld::kTolerance;
  const Eigen::VectorXd q = scene.q_initial;
  const Eigen::VectorXd at_rest = Eigen::VectorXd::Zero(q.size());
  const auto check = [&](const FixedDistanceWorld& world, bool* valid) {
    const testing::StaticCertifier fixed(scene, bounds, world, s);
    const EdgeCertifier& certifier = fixed.certifier();
    const auto query = fixed.model().new_query();
    CertifierStats stats;
    std::vector<double> eta;
    if (valid) *valid = certifier.clearance_for_motion(*query, q, at_rest, eta, stats);
    std::uint32_t witness = 99;
    const bool invalid = certifier.proves_invalid(*query, q, stats, &witness);
    if (invalid) EXPECT_EQ(witness, 0u);
    return invalid;
  };
  bool valid = true;
  // Distance s + tol/2: the validity check fails it (η = s - tol/2), nothing proves it invalid.
  EXPECT_FALSE(check(FixedDistanceWorld(s, s + kTol / 2), &valid));
  EXPECT_FALSE(valid);
  // Distance s - tol/2: the loosest bound, s - 1.5 tol, is already a proof.
  EXPECT_TRUE(check(FixedDistanceWorld(s, s - kTol / 2), nullptr));
  // Distance s - tol/4 with η = d - tol/2 = s - 0.75 tol: only closer_than proves it, and an
  // engine without such proofs leaves it unproven.
  EXPECT_TRUE(check(FixedDistanceWorld(s, s - kTol / 4, 0.5, true), nullptr));
  EXPECT_FALSE(check(FixedDistanceWorld(s, s - kTol / 4, 0.5, false), nullptr));
  EXPECT_FALSE(check(FixedDistanceWorld(s, s + 0.1), nullptr));
}

/// An edge whose every point is s + tol/2 away: certify() proves it Free, and the probes (whose
/// validity checks fail there) must not declare it blocked.
TEST(Roadmap, ProbesDoNotBlockAnEdgeCertifyProvesFree) {
  const Scene scene = dexterity();
  constexpr double kTol = FixedDistanceWorld::kTolerance;
  const FixedDistanceWorld world(scene.options.safety_distance,
                                 scene.options.safety_distance + kTol / 2);
  // Short enough that every pair's motion bound is far below tol: no bisection needed.
  const Eigen::VectorXd q_a = scene.q_initial;
  const Eigen::VectorXd q_b = q_a + Eigen::VectorXd::Constant(q_a.size(), 1e-7);
  for (const bool probing : {true, false}) {
    RoadmapOptions options;
    options.probe_before_resolving = probing;
    Roadmap roadmap(scene, world, options);
    // Taken-over path vertices start unresolved, so the probes run; separate paths leave the
    // edge between them Unknown.
    roadmap.add_certified_path({q_a});
    roadmap.add_certified_path({q_b});
    ASSERT_EQ(roadmap.num_edges(), 1);
    ASSERT_FALSE(roadmap.node(0).resolved);
    EXPECT_EQ(roadmap.certify_edge(0), EdgeState::Free) << "probing " << probing;
    EXPECT_EQ(roadmap.stats().edges_probed_blocked, 0u);
    EXPECT_TRUE(roadmap.node(0).resolved);
  }
}

/// A robot without collision geometry has no static pairs: every edge is Free, probes or not.
TEST(Roadmap, PairFreeRobotHasFreeEdges) {
  Scene scene = dexterity();
  scene.robot = RobotModel::from_urdf_string(R"(<robot name="bare">
  <link name="base"/><link name="arm"/><link name="tool0"/>
  <joint name="spin" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="lift" type="revolute"><parent link="arm"/><child link="tool0"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>)",
                                             "", "bare.urdf");
  scene.q_initial = Eigen::VectorXd::Zero(2);
  const ProximityClearanceWorld world(scene);
  Roadmap roadmap(scene, world, RoadmapOptions{});
  ASSERT_EQ(roadmap.model().num_pairs(), 0u);
  ASSERT_EQ(roadmap.grow(12, {}), 12);
  ASSERT_GT(roadmap.num_edges(), 0);
  ASSERT_FALSE(roadmap.node(0).resolved);
  for (int e = 0; e < roadmap.num_edges(); ++e) EXPECT_EQ(roadmap.certify_edge(e), EdgeState::Free);
}

}  // namespace
}  // namespace attache::motion
