// GJK with hull support mapping (hill climbing, warm-started) against GJK with the linear scan
// over every vertex (the implementation before hulls) on a fixed random set of pairs: real robot
// links and scene objects, their decomposition nodes, and degenerate sets (flat, collinear,
// single points). Bounds, witnesses and overlap flags must agree to 1e-12 relative.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/scene_loader.h"
#include "proximity/distance_mesh.h"
#include "proximity/gjk.h"
#include "test_shapes.h"

namespace attache::proximity {
namespace {

constexpr double kRelative = 1e-12;
constexpr int kPosesPerPair = 6;
/// Share of GJK runs that must be identical in every field (measured: 98.9-100 %).
constexpr double kIdenticalShare = 0.97;

struct Set {
  const std::vector<Vec3>* vertices;
  std::vector<std::uint32_t> indices;
  std::unique_ptr<ConvexHull> hull;
};

Set make_set(const std::vector<Vec3>& v, std::vector<std::uint32_t> idx) {
  Set s{&v, std::move(idx), nullptr};
  s.hull = std::make_unique<ConvexHull>(v.data(), s.indices.data(),
                                        static_cast<std::uint32_t>(s.indices.size()));
  return s;
}

VertexSet view(const Set& s, bool with_hull) {
  return {s.vertices->data(), s.indices.data(), static_cast<std::uint32_t>(s.indices.size()),
          with_hull ? s.hull.get() : nullptr};
}

void expect_close(double a, double b, const char* what) {
  if (std::isinf(a) || std::isinf(b)) {
    EXPECT_EQ(a, b) << what;
    return;
  }
  EXPECT_LE(std::abs(a - b), kRelative * std::max({std::abs(a), std::abs(b), 1e-300})) << what;
}

struct Tally {
  int pairs = 0, identical = 0, overlapping = 0, upper_differs = 0;
};

void compare(const Set& a, const Set& b, const Isometry3& X_AB, const GjkOptions& o, Tally& t) {
  const GjkResult scan = gjk_distance(view(a, false), view(b, false), X_AB, o);
  const GjkResult climb = gjk_distance(view(a, true), view(b, true), X_AB, o);
  ++t.pairs;
  t.overlapping += scan.overlap;
  EXPECT_EQ(scan.overlap, climb.overlap);
  expect_close(scan.lower_bound, climb.lower_bound, "lower bound");
  expect_close(scan.hull_distance, climb.hull_distance, "hull distance");
  // The closest vertex pair seen depends on which of several tied vertices each support call
  // returns; the climb returns the scan's choice among hull vertices, but a scan may also pick
  // a tied point inside a hull face. So: a real pair, never below the certified bound.
  if (!climb.overlap) {
    const Vec3 w = X_AB * (*b.vertices)[climb.vertex_b] - (*a.vertices)[climb.vertex_a];
    EXPECT_EQ(climb.upper_bound, w.norm());
    EXPECT_GE(climb.upper_bound, climb.lower_bound * (1 - kRelative));
  }
  t.upper_differs += scan.upper_bound != climb.upper_bound;
  t.identical += scan.lower_bound == climb.lower_bound &&
                 scan.hull_distance == climb.hull_distance &&
                 scan.upper_bound == climb.upper_bound && scan.vertex_a == climb.vertex_a &&
                 scan.vertex_b == climb.vertex_b && scan.iterations == climb.iterations;
}

/// Every mesh of the scene, and the decomposition nodes two levels down, as vertex sets.
void collect_sets(const Scene& scene, std::vector<std::unique_ptr<DistanceMesh>>& keep,
                  std::vector<Set>& out) {
  std::vector<const TriangleMesh*> meshes;
  for (const auto& link : scene.robot->links()) meshes.push_back(&link.collision_L);
  for (const auto& o : scene.statics) meshes.push_back(&o.mesh_O);
  for (const auto& o : scene.movables) meshes.push_back(&o.mesh_O);
  for (const TriangleMesh* m : meshes) {
    if (m->empty()) continue;
    keep.push_back(std::make_unique<DistanceMesh>(std::make_shared<const TriangleMesh>(*m)));
    const DistanceMesh& dm = *keep.back();
    out.push_back(make_set(dm.mesh().vertices(), dm.root().vertices));
    if (dm.root().triangles.size() >= 4)
      for (int c = 0; c < 2; ++c) {
        const DecompositionNode* n = dm.root().child(c, dm.mesh());
        out.push_back(make_set(dm.mesh().vertices(), n->vertices));
      }
  }
}

TEST(GjkHullSupport, SameDistancesAsTheLinearScanOnSceneMeshes) {
  std::mt19937 rng(11);
  for (const char* name : {"tables", "dexterity_board"}) {
    const Scene scene = load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + name + ".yaml");
    std::vector<std::unique_ptr<DistanceMesh>> keep;
    std::vector<Set> sets;
    collect_sets(scene, keep, sets);
    ASSERT_GT(sets.size(), 10u);
    Tally t;
    std::uniform_int_distribution<std::size_t> pick(0, sets.size() - 1);
    for (int k = 0; k < 150; ++k) {
      const Set& a = sets[pick(rng)];
      const Set& b = sets[pick(rng)];
      for (int p = 0; p < kPosesPerPair; ++p) {
        // Apart (most), touching distance and overlapping, as the planner meets them.
        const Isometry3 X_AB = testing::random_pose(rng, p < 2 ? 0.2 : 1.0);
        GjkOptions o;
        compare(a, b, X_AB, o, t);
        o.stop_lower_bound = 0.05;  // a bounded query's early exit
        compare(a, b, X_AB, o, t);
        o = GjkOptions();
        o.initial_direction_A = Vec3(0.3, -1, 0.2);  // a coherence warm start
        compare(a, b, X_AB, o, t);
      }
    }
    EXPECT_GT(t.overlapping, 0) << name;
    EXPECT_LT(t.overlapping, t.pairs) << name;
    // Ties the climb cannot reproduce (a scan keeping a point inside a hull face) are rare:
    // nearly every run visits the same vertices in the same iterations.
    EXPECT_GE(t.identical, t.pairs * kIdenticalShare)
        << name << ": " << t.identical << " of " << t.pairs;
    std::printf("%s: %d runs, %d overlapping, %d identical, %d with another upper bound\n", name,
                t.pairs, t.overlapping, t.identical, t.upper_differs);
  }
}

// give_up_below (lower-bound queries on pairs they split anyway): a run whose hulls are at
// least that far apart never gives up and answers exactly as without it; a closer one may stop
// early, with a lower bound that is still certified and below the give-up level.
TEST(Gjk, GiveUpBelowStopsOnlyOnceTheHullsAreProvenCloser) {
  std::mt19937 rng(17);
  const Scene scene = load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/dexterity_board.yaml");
  std::vector<std::unique_ptr<DistanceMesh>> keep;
  std::vector<Set> sets;
  collect_sets(scene, keep, sets);
  std::uniform_int_distribution<std::size_t> pick(0, sets.size() - 1);
  int farther = 0, closer = 0, gave_up = 0;
  for (int k = 0; k < 600; ++k) {
    const Set& a = sets[pick(rng)];
    const Set& b = sets[pick(rng)];
    const Isometry3 X_AB = testing::random_pose(rng, 0.6);
    const GjkResult full = gjk_distance(view(a, true), view(b, true), X_AB);
    if (full.overlap) continue;
    for (double level : {0.5 * full.hull_distance, 0.999 * full.hull_distance,
                         1.2 * full.hull_distance + 1e-3, 3.0 * full.hull_distance + 1e-2}) {
      GjkOptions o;
      o.give_up_below = level;
      const GjkResult g = gjk_distance(view(a, true), view(b, true), X_AB, o);
      EXPECT_LE(g.lower_bound, full.hull_distance * (1 + kRelative) + 1e-15) << k;
      if (level <= full.hull_distance) {
        ++farther;
        EXPECT_EQ(g.lower_bound, full.lower_bound) << k;
        EXPECT_EQ(g.hull_distance, full.hull_distance) << k;
        EXPECT_EQ(g.upper_bound, full.upper_bound) << k;
        EXPECT_EQ(g.iterations, full.iterations) << k;
      } else {
        ++closer;
        EXPECT_LE(g.iterations, full.iterations) << k;
        if (g.iterations < full.iterations) {
          ++gave_up;
          EXPECT_LT(g.hull_distance, level) << k;  // stopped on a proof of "closer"
          EXPECT_LT(g.lower_bound, level) << k;
        }
      }
    }
  }
  EXPECT_GT(farther, 200);
  EXPECT_GT(gave_up, 50) << "of " << closer;
}

TEST(GjkHullSupport, SameDistancesOnDegenerateSets) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<std::vector<Vec3>> clouds(5);
  for (int i = 0; i < 60; ++i) {
    clouds[0].emplace_back(u(rng), u(rng), 0);                             // flat plate
    clouds[1].emplace_back(u(rng), 0, 0);                                  // segment on x
    clouds[3].emplace_back(u(rng), u(rng), u(rng));                        // blob
    clouds[4].push_back(Vec3(u(rng), u(rng), u(rng)).normalized() * 0.1);  // sphere
  }
  clouds[1].push_back(clouds[1][3]);
  clouds[2].assign(7, Vec3(0.05, 0.01, -0.02));  // one repeated point
  std::vector<Set> sets;
  for (const auto& c : clouds) {
    std::vector<std::uint32_t> idx(c.size());
    for (std::uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
    sets.push_back(make_set(c, idx));
  }
  EXPECT_EQ(sets[0].hull->dimension(), 2);
  EXPECT_EQ(sets[1].hull->dimension(), 1);
  EXPECT_EQ(sets[2].hull->dimension(), 0);
  Tally t;
  for (const Set& a : sets)
    for (const Set& b : sets)
      for (int p = 0; p < 40; ++p) compare(a, b, testing::random_pose(rng, 0.25), {}, t);
  EXPECT_GT(t.overlapping, 0);
  EXPECT_GE(t.identical, t.pairs * kIdenticalShare) << t.identical << " of " << t.pairs;
}

}  // namespace
}  // namespace attache::proximity
