// Mesh distance (paper §IV) against brute force on >= 2000 random pairs per category, with and
// without the lazily built decomposition cache, and the bounded / lower-bound contracts on the
// same data.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <random>

#include "proximity/gjk.h"
#include "proximity/mesh_distance.h"
#include "proximity/triangle_distance.h"
#include "test_shapes.h"

namespace attache::proximity {
namespace {

using testing::make_cube_frame;
using testing::make_l_shape;
using testing::make_torus;
using testing::random_pose;
using testing::random_rotation;

constexpr int kPairsPerCategory = 2000;

struct Poses {
  Isometry3 X_WA, X_WB;
};
using PoseGenerator = std::function<Poses(std::mt19937&, int)>;

double point_to_mesh_triangle(const TriangleMesh& m, const Isometry3& X_WM, int t,
                              const Vec3& p_W) {
  const Vec3 a = X_WM * m.corner(t, 0), b = X_WM * m.corner(t, 1), c = X_WM * m.corner(t, 2);
  return (closest_point_on_triangle(p_W, a, b, c) - p_W).norm();
}

struct SweepCounters {
  int intersecting = 0;
  int hulls_overlap_meshes_apart = 0;
};

/// The core check: exact (cached and uncached, with and without coherence) equals brute force
/// within `tol`; bounded and lower-bound queries honour their contracts.
void sweep_into(SweepCounters& counters, const TriangleMesh& a, const TriangleMesh& b,
                const PoseGenerator& gen, double tol, bool cross_check, int pairs) {
  const DistanceMesh da(std::make_shared<TriangleMesh>(a)), db(std::make_shared<TriangleMesh>(b));
  MeshDistanceScratch scratch;
  PairCoherence coherence;
  MeshDistanceOptions cached, uncached;
  uncached.use_cache = false;
  std::mt19937 rng(12345);
  // Slivers fix their plane only to ~eps_mach * length / width; points on them are checked by
  // a routine with the same conditioning.
  const double point_tol = cross_check ? 1e-7 : tol;
  std::vector<std::uint32_t> all_a(a.num_vertices()), all_b(b.num_vertices());
  for (std::uint32_t i = 0; i < all_a.size(); ++i) all_a[i] = i;
  for (std::uint32_t i = 0; i < all_b.size(); ++i) all_b[i] = i;
  for (int i = 0; i < pairs; ++i) {
    const Poses P = gen(rng, i);
    const DistanceResult ref = mesh_distance_brute_force(a, P.X_WA, b, P.X_WB, cross_check);
    const double truth = ref.distance;
    if (ref.intersecting) ++counters.intersecting;
    if (truth > 0) {
      const GjkResult g =
          gjk_distance({a.vertices().data(), all_a.data(), (std::uint32_t)all_a.size()},
                       {b.vertices().data(), all_b.data(), (std::uint32_t)all_b.size()},
                       P.X_WA.inverse() * P.X_WB);
      if (g.overlap || g.lower_bound == 0) ++counters.hulls_overlap_meshes_apart;
    }
    for (int variant = 0; variant < 3; ++variant) {
      const MeshDistanceOptions& opt = variant == 1 ? uncached : cached;
      PairCoherence* coh = variant == 2 ? &coherence : nullptr;
      const DistanceResult r =
          mesh_distance(da, P.X_WA, db, P.X_WB, QueryRequest::exact(), scratch, coh, opt);
      ASSERT_NEAR(r.distance, truth, tol) << "pair " << i << " variant " << variant;
      ASSERT_TRUE(r.has_points);
      ASSERT_GE(r.triangle_a, 0);
      ASSERT_GE(r.triangle_b, 0);
      EXPECT_NEAR((r.q_W - r.p_W).norm(), r.distance, tol);
      EXPECT_LE(point_to_mesh_triangle(a, P.X_WA, r.triangle_a, r.p_W), point_tol);
      EXPECT_LE(point_to_mesh_triangle(b, P.X_WB, r.triangle_b, r.q_W), point_tol);
      EXPECT_EQ(r.intersecting, ref.intersecting && r.distance == 0 ? true : r.intersecting);
    }
    // Bounded: thresholds just above and below the truth, both engines' settings.
    const double delta = std::max(10 * tol, 1e-3 * truth);
    for (const MeshDistanceOptions* opt : {&cached, &uncached}) {
      const DistanceResult above = mesh_distance(
          da, P.X_WA, db, P.X_WB, QueryRequest::bounded(truth + delta), scratch, nullptr, *opt);
      ASSERT_FALSE(above.at_least_threshold) << "pair " << i;
      EXPECT_LT(above.distance, truth + delta);
      EXPECT_GE(above.distance, truth - tol);
      if (above.has_points) EXPECT_NEAR((above.q_W - above.p_W).norm(), above.distance, tol);
      if (truth - delta > 0) {
        const DistanceResult below = mesh_distance(
            da, P.X_WA, db, P.X_WB, QueryRequest::bounded(truth - delta), scratch, nullptr, *opt);
        ASSERT_TRUE(below.at_least_threshold) << "pair " << i;
        EXPECT_GE(below.distance, truth - delta);
        EXPECT_LE(below.distance, truth + tol);
      }
    }
    // Cutoff: below it the exact answer, at or above it a certified "beyond".
    for (const MeshDistanceOptions* opt : {&cached, &uncached}) {
      const DistanceResult near =
          mesh_distance(da, P.X_WA, db, P.X_WB, QueryRequest::exact().with_cutoff(truth + delta),
                        scratch, nullptr, *opt);
      ASSERT_FALSE(near.beyond_cutoff) << "pair " << i;
      ASSERT_NEAR(near.distance, truth, tol) << "pair " << i;
      if (truth - delta > 0) {
        const DistanceResult far =
            mesh_distance(da, P.X_WA, db, P.X_WB, QueryRequest::exact().with_cutoff(truth - delta),
                          scratch, nullptr, *opt);
        ASSERT_TRUE(far.beyond_cutoff) << "pair " << i;
        EXPECT_EQ(far.distance, truth - delta);
        const DistanceResult lb = mesh_distance(
            da, P.X_WA, db, P.X_WB, QueryRequest::lower_bound(1e-3).with_cutoff(truth - delta),
            scratch, nullptr, *opt);
        ASSERT_LE(lb.distance, truth + tol) << "pair " << i;
        ASSERT_GE(lb.distance, truth - delta - 1e-3 - tol) << "pair " << i;
      }
    }
    // Lower bound within eps: L <= truth <= L + eps.
    for (double eps : {0.0, 1e-4, 1e-2}) {
      const DistanceResult lb =
          mesh_distance(da, P.X_WA, db, P.X_WB, QueryRequest::lower_bound(eps), scratch, &coherence,
                        i % 2 ? cached : uncached);
      ASSERT_LE(lb.distance, truth + tol) << "pair " << i << " eps " << eps;
      ASSERT_GE(lb.distance, truth - eps - tol) << "pair " << i << " eps " << eps;
    }
  }
}

SweepCounters sweep(const TriangleMesh& a, const TriangleMesh& b, const PoseGenerator& gen,
                    double tol, bool cross_check = false, int pairs = kPairsPerCategory) {
  SweepCounters counters;
  sweep_into(counters, a, b, gen, tol, cross_check, pairs);
  return counters;
}

TriangleMesh sphere(double r) {
  return make_sphere(r, 8, 5);
}

TEST(MeshDistance, ConvexConvex) {
  const TriangleMesh a = sphere(0.1), b = make_box(Vec3(0.2, 0.1, 0.05));
  const auto c = sweep(
      a, b,
      [](std::mt19937& rng, int) {
        return Poses{random_pose(rng, 0.1), random_pose(rng, 0.3)};
      },
      1e-9);
  EXPECT_GT(c.intersecting, 0);  // the sweep covers interpenetration too
  const TriangleMesh cyl = make_cylinder(0.05, 0.3, 10);
  sweep(
      cyl, make_box(Vec3(0.1, 0.1, 0.1)),
      [](std::mt19937& rng, int) {
        return Poses{random_pose(rng, 0.1), random_pose(rng, 0.3)};
      },
      1e-9, false, 500);
}

TEST(MeshDistance, NonConvexTorusLShapeAndHollowCube) {
  const TriangleMesh torus = make_torus(0.1, 0.03, 8, 4);
  const TriangleMesh ell = make_l_shape(0.2, 0.05, 0.05);
  sweep(
      torus, ell,
      [](std::mt19937& rng, int) {
        return Poses{random_pose(rng, 0.1), random_pose(rng, 0.25)};
      },
      1e-9);
  const TriangleMesh frame = make_cube_frame(0.3, 0.05);
  sweep(
      frame, torus,
      [](std::mt19937& rng, int) {
        return Poses{random_pose(rng, 0.05), random_pose(rng, 0.3)};
      },
      1e-9, false, 1000);
}

TEST(MeshDistance, InterlockingHullsOverlapMeshesApart) {
  // Two chain-linked tori, perturbed: the hulls always overlap, the meshes mostly do not.
  const TriangleMesh torus = make_torus(0.1, 0.02, 10, 4);
  const auto c = sweep(
      torus, torus,
      [](std::mt19937& rng, int) {
        std::uniform_real_distribution<double> u(-1, 1);
        Isometry3 X_WB = Isometry3::Identity();
        X_WB.linear() = (Eigen::AngleAxisd(M_PI / 2 + 0.2 * u(rng), Vec3::UnitX()) *
                         Eigen::AngleAxisd(0.2 * u(rng), Vec3::UnitZ()))
                            .toRotationMatrix();
        X_WB.translation() = Vec3(0.1 + 0.03 * u(rng), 0.03 * u(rng), 0.03 * u(rng));
        const Isometry3 X = random_pose(rng, 1);  // common motion
        return Poses{X, X * X_WB};
      },
      1e-9);
  EXPECT_GT(c.hulls_overlap_meshes_apart, kPairsPerCategory / 2);
  // A rod through the hole of a hollow cube without touching it.
  const TriangleMesh frame = make_cube_frame(0.3, 0.05);
  const TriangleMesh rod = make_box(Vec3(0.04, 0.04, 0.6));
  const auto c2 = sweep(
      frame, rod,
      [](std::mt19937& rng, int) {
        std::uniform_real_distribution<double> u(-1, 1);
        Isometry3 X_WB = Isometry3::Identity();
        X_WB.linear() = (Eigen::AngleAxisd(0.15 * u(rng), Vec3::UnitX()) *
                         Eigen::AngleAxisd(0.15 * u(rng), Vec3::UnitY()))
                            .toRotationMatrix();
        X_WB.translation() = Vec3(0.06 * u(rng), 0.06 * u(rng), 0.1 * u(rng));
        return Poses{Isometry3::Identity(), X_WB};
      },
      1e-9, false, 1000);
  EXPECT_GT(c2.hulls_overlap_meshes_apart, 500);
}

TEST(MeshDistance, TouchingContacts) {
  // Move B along its closest-point vector until it touches A (distance ~ 1e-16).
  const TriangleMesh a = make_torus(0.1, 0.03, 8, 4), b = make_box(Vec3(0.05, 0.08, 0.03));
  sweep(
      a, b,
      [&](std::mt19937& rng, int) {
        Poses P{random_pose(rng, 0.05), random_pose(rng, 0.3)};
        const DistanceResult r = mesh_distance_brute_force(a, P.X_WA, b, P.X_WB);
        P.X_WB.pretranslate(r.p_W - r.q_W);
        return P;
      },
      1e-9);
}

TEST(MeshDistance, CoplanarFaces) {
  const TriangleMesh a = make_box(Vec3(0.2, 0.2, 0.1)), b = make_box(Vec3(0.1, 0.15, 0.1));
  sweep(
      a, b,
      [](std::mt19937& rng, int i) {
        std::uniform_real_distribution<double> u(-1, 1);
        const double gaps[] = {0.0, 1e-12, 1e-9, 1e-6, 1e-3, 0.02};
        const double gap = gaps[i % 6];
        Isometry3 X_AB = Isometry3::Identity();
        X_AB.linear() =
            Eigen::AngleAxisd(i % 4 == 0 ? 0.0 : M_PI * u(rng), Vec3::UnitZ()).toRotationMatrix();
        if (i % 2)  // stacked: B's bottom face on A's top face
          X_AB.translation() = Vec3(0.15 * u(rng), 0.15 * u(rng), 0.1 + gap);
        else  // side by side: bottom and top faces coplanar
          X_AB.translation() = Vec3(0.15 + 0.09 + gap, 0.1 * u(rng), 0.0);
        const Isometry3 X = random_pose(rng, 1);
        return Poses{X, X * X_AB};
      },
      1e-9);
}

TEST(MeshDistance, ParallelEdges) {
  const TriangleMesh a = make_box(Vec3(0.2, 0.3, 0.1)), b = make_box(Vec3(0.1, 0.2, 0.1));
  sweep(
      a, b,
      [](std::mt19937& rng, int i) {
        std::uniform_real_distribution<double> u(-1, 1);
        const double angle = i % 4 == 0 ? 0.0 : std::pow(10.0, -3 - 10 * std::abs(u(rng)));
        Isometry3 X_AB = Isometry3::Identity();
        X_AB.linear() = (Eigen::AngleAxisd(M_PI / 2 * (i % 4), Vec3::UnitY()) *
                         Eigen::AngleAxisd(angle, Vec3(u(rng), u(rng), u(rng)).normalized()))
                            .toRotationMatrix();
        // Edge along y of A next to an edge along y of B, diagonal gap.
        const double gx = 1e-3 * std::abs(u(rng)), gz = 1e-3 * std::abs(u(rng));
        X_AB.translation() = Vec3(0.15 + gx, 0.1 * u(rng), 0.1 + gz);
        const Isometry3 X = random_pose(rng, 1);
        return Poses{X, X * X_AB};
      },
      1e-9);
}

TEST(MeshDistance, DegenerateAndSliverTriangles) {
  std::mt19937 rng(5);
  const TriangleMesh soup_a = testing::make_degenerate_soup(rng, 24, 0.1);
  const TriangleMesh soup_b = testing::make_degenerate_soup(rng, 24, 0.1);
  sweep(
      soup_a, soup_b,
      [](std::mt19937& r, int) {
        return Poses{random_pose(r, 0.05), random_pose(r, 0.2)};
      },
      1e-9, /*cross_check=*/true);
}

TEST(MeshDistance, LargeScaleDifferences) {
  // A table of 2 m x 1 m (top and four legs) against millimetre parts, near and far, also
  // 1 km from the origin (relative tolerance 1e-9 of the coordinates).
  TriangleMesh table = make_box(Vec3(2.0, 1.0, 0.05));
  table.scale(Vec3::Ones());
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      table.append(make_box(Vec3(0.05, 0.05, 0.7)),
                   Isometry3(Eigen::Translation3d(0.95 * sx, 0.45 * sy, -0.375)));
  const TriangleMesh part = make_box(Vec3(0.005, 0.003, 0.002));
  for (double far : {0.0, 1000.0}) {
    const Vec3 origin(far, -far, 0.5 * far);
    const double tol = 1e-9 * std::max(1.0, far);
    sweep(
        table, part,
        [&](std::mt19937& rng, int i) {
          std::uniform_real_distribution<double> u(-1, 1);
          Isometry3 X_WB = Isometry3::Identity();
          X_WB.linear() = random_rotation(rng);
          const double h =
              i % 2 ? std::pow(10.0, -1 - 5 * std::abs(u(rng))) : 0.3 * std::abs(u(rng));
          X_WB.translation() =
              origin + Vec3(1.2 * u(rng), 0.7 * u(rng), 0.025 + 0.004 + h * u(rng));
          return Poses{Isometry3(Eigen::Translation3d(origin)), X_WB};
        },
        tol, false, far == 0 ? kPairsPerCategory : 1000);
  }
}

TEST(MeshDistance, CacheIsBuiltLazilyOnlyWhereNeeded) {
  const TriangleMesh torus = make_torus(0.1, 0.02, 32, 16);
  const DistanceMesh da(std::make_shared<TriangleMesh>(torus));
  const DistanceMesh db(std::make_shared<TriangleMesh>(make_box(Vec3(0.01, 0.01, 0.01))));
  EXPECT_EQ(da.cached_nodes(), 1u);
  MeshDistanceScratch scratch;
  MeshDistanceOptions no_cache;
  no_cache.use_cache = false;
  // Without the cache nothing is kept, even when the hulls overlap (box in the torus' hole).
  const DistanceResult r0 = mesh_distance(da, Isometry3::Identity(), db, Isometry3::Identity(),
                                          QueryRequest::exact(), scratch, nullptr, no_cache);
  EXPECT_EQ(da.cached_nodes(), 1u);
  // With it, only the nodes the query descends into are built: far less than the full tree.
  const DistanceResult r1 = mesh_distance(da, Isometry3::Identity(), db, Isometry3::Identity(),
                                          QueryRequest::exact(), scratch);
  EXPECT_DOUBLE_EQ(r0.distance, r1.distance);
  EXPECT_NEAR(r1.distance, 0.1 - 0.02 - 0.005 * std::sqrt(2.0), 2e-3);
  EXPECT_GT(da.cached_nodes(), 1u);
  EXPECT_LT(da.cached_nodes(), torus.num_triangles() / 2);
}

TEST(MeshDistance, WarmCacheBuildsWhatQueriesReachAndQueriesAnswerTheSame) {
  const auto torus = std::make_shared<TriangleMesh>(make_torus(0.1, 0.02, 32, 16));
  const auto box = std::make_shared<TriangleMesh>(make_box(Vec3(0.01, 0.01, 0.01)));
  const DistanceMesh cold(torus), warm(torus), db(box);
  const std::size_t triangles = torus->num_triangles();
  const MeshDistanceOptions options;  // what the queries below run with
  DistanceMesh::WarmLimits limits;
  limits.leaf_triangles = options.leaf_triangles;
  limits.hull_max_vertices = options.gjk_max_vertices;
  const std::size_t full = warm.warm_cache(limits);
  const std::size_t built = warm.cached_nodes();
  // Down to the leaves queries resolve triangle by triangle, not to single triangles.
  EXPECT_GT(built, triangles / options.leaf_triangles);
  EXPECT_LT(built, 2 * triangles - 1);
  EXPECT_EQ(warm.warm_cache(limits), full);  // idempotent
  MeshDistanceScratch scratch;
  std::mt19937 rng(4);
  for (int i = 0; i < 200; ++i) {
    // Half the poses put the box in or against the ring, where queries descend to the leaves.
    Isometry3 X_WB = random_pose(rng, i % 2 ? 0.15 : 0.02);
    if (i % 2 == 0) X_WB.translation() += Vec3(0.1, 0, 0);
    for (const QueryRequest& request :
         {QueryRequest::exact(), QueryRequest::lower_bound(1e-4), QueryRequest::bounded(0.01)}) {
      const DistanceResult a =
          mesh_distance(cold, Isometry3::Identity(), db, X_WB, request, scratch, nullptr, options);
      const DistanceResult b =
          mesh_distance(warm, Isometry3::Identity(), db, X_WB, request, scratch, nullptr, options);
      EXPECT_EQ(a.distance, b.distance) << i;
    }
  }
  EXPECT_GT(cold.cached_nodes(), 1u);     // the poses did reach below the root
  EXPECT_EQ(warm.cached_nodes(), built);  // and found nothing left to build

  // A budget keeps the upper levels only, passing it by at most one split.
  const DistanceMesh capped(torus);
  const std::size_t root = triangles + torus->num_vertices();
  limits.max_indices = 3 * root;
  const std::size_t held = capped.warm_cache(limits);
  EXPECT_GE(held, limits.max_indices);
  EXPECT_LT(held, limits.max_indices + triangles + 2 * torus->num_vertices());
  EXPECT_GT(capped.cached_nodes(), 3u);
  EXPECT_LT(capped.cached_nodes(), 64u);
  EXPECT_LT(held, full);

  // A stop request ends it early (polled every few hundred nodes); the rest stays lazy.
  const auto fine = std::make_shared<TriangleMesh>(make_torus(0.1, 0.02, 128, 64));
  const DistanceMesh whole(fine), stopped(fine);
  limits.max_indices = std::numeric_limits<std::size_t>::max();
  whole.warm_cache(limits);
  stopped.warm_cache(limits, [] { return true; });
  EXPECT_GT(stopped.cached_nodes(), 1u);
  EXPECT_LT(stopped.cached_nodes(), whole.cached_nodes() / 4);
}

TEST(MeshDistance, CoherenceReusesTheLastPairOnlyAtTheSamePoseAndMeshes) {
  const auto torus = std::make_shared<TriangleMesh>(make_torus(0.1, 0.02, 32, 16));
  const auto other = std::make_shared<TriangleMesh>(make_torus(0.1, 0.012, 32, 16));
  const auto ball = std::make_shared<TriangleMesh>(make_sphere(0.05, 16, 8));
  const DistanceMesh da(torus), db(ball), dc(other);
  ASSERT_EQ(torus->num_triangles(), other->num_triangles());
  MeshDistanceScratch scratch;
  std::mt19937 rng(21);
  int reused = 0;
  for (int i = 0; i < 200; ++i) {
    const Isometry3 X_WA = random_pose(rng, 0.05), X_WB = random_pose(rng, 0.2);
    PairCoherence c;
    const DistanceResult check =
        mesh_distance(da, X_WA, db, X_WB, QueryRequest::bounded(0.05), scratch, &c);
    if (check.at_least_threshold || check.intersecting || c.triangle_a < 0) continue;
    PairCoherence fresh = c;
    fresh.measured_a = nullptr;  // forces the seed pair to be measured again
    QueryStats st_reuse, st_fresh;
    const QueryRequest lb = QueryRequest::lower_bound(1e-4);
    const DistanceResult r = mesh_distance(da, X_WA, db, X_WB, lb, scratch, &c, {}, &st_reuse);
    const DistanceResult f = mesh_distance(da, X_WA, db, X_WB, lb, scratch, &fresh, {}, &st_fresh);
    ASSERT_EQ(r.distance, f.distance) << i;
    ASSERT_EQ(r.p_W, f.p_W) << i;
    ASSERT_EQ(r.q_W, f.q_W) << i;
    ASSERT_EQ(r.triangle_a, f.triangle_a) << i;
    EXPECT_EQ(st_reuse.triangle_tests + 1, st_fresh.triangle_tests) << i;
    ++reused;
    // The same coherence at another pose (B moved 5 mm away from A: farther apart, so a
    // remembered distance would claim too little), or for a thinner torus with as many
    // triangles, must not take the remembered distance: the lower bound stays certified.
    PairCoherence moved = c;
    const Vec3 away = (X_WB.translation() - X_WA.translation()).normalized();
    const Isometry3 X_WB2 = Eigen::Translation3d(0.005 * away) * X_WB;
    const DistanceResult m = mesh_distance(da, X_WA, db, X_WB2, lb, scratch, &moved);
    const double truth2 =
        mesh_distance(da, X_WA, db, X_WB2, QueryRequest::exact(), scratch).distance;
    EXPECT_LE(m.distance, truth2 + 1e-12) << i;
    EXPECT_GE(m.distance, truth2 - 1e-4 - 1e-12) << i;
    PairCoherence thin = c;
    const DistanceResult t = mesh_distance(dc, X_WA, db, X_WB, lb, scratch, &thin);
    const double truth3 =
        mesh_distance(dc, X_WA, db, X_WB, QueryRequest::exact(), scratch).distance;
    EXPECT_LE(t.distance, truth3 + 1e-12) << i;
    EXPECT_GE(t.distance, truth3 - 1e-4 - 1e-12) << i;
  }
  EXPECT_GT(reused, 20);
}

TEST(MeshDistance, WorkIsFarBelowBruteForce) {
  const TriangleMesh a = make_torus(0.1, 0.02, 64, 32), b = make_sphere(0.05, 24, 12);
  const DistanceMesh da(std::make_shared<TriangleMesh>(a)), db(std::make_shared<TriangleMesh>(b));
  MeshDistanceScratch scratch;
  std::mt19937 rng(9);
  for (bool cache : {true, false}) {
    MeshDistanceOptions opt;
    opt.use_cache = cache;
    long tests = 0;
    for (int i = 0; i < 50; ++i) {
      QueryStats st;
      mesh_distance(da, random_pose(rng, 0.1), db, random_pose(rng, 0.3), QueryRequest::exact(),
                    scratch, nullptr, opt, &st);
      tests += st.triangle_tests;
    }
    // 4096 x 528 triangle pairs for brute force; ours examines a tiny fraction.
    EXPECT_LT(tests / 50, 2000) << "cache " << cache;
  }
}

}  // namespace
}  // namespace attache::proximity
