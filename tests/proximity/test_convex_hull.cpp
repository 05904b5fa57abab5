// Convex hulls for GJK's support mapping: known hulls (counts, which vertices), exactness at one
// ulp, degenerate sets (coplanar, collinear, repeated points), and hill-climbed support against
// a scan of every input point on random clouds, on real robot and scene meshes and on their
// decomposition nodes, from every start vertex.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "core/scene_loader.h"
#include "proximity/convex_hull.h"
#include "proximity/distance_mesh.h"
#include "proximity/exact_predicates.h"
#include "proximity/gjk.h"
#include "test_shapes.h"

namespace attache::proximity {
namespace {

constexpr int kDirections = 400;

std::vector<std::uint32_t> iota_indices(std::size_t n) {
  std::vector<std::uint32_t> idx(n);
  for (std::uint32_t i = 0; i < n; ++i) idx[i] = i;
  return idx;
}

Vec3 random_direction(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  Vec3 d(g(rng), g(rng), g(rng));
  return d.normalized();
}

double dot(const Vec3& d, const Vec3& v) {
  return d.x() * v.x() + d.y() * v.y() + d.z() * v.z();
}

/// Slack for a floating-point tie between two vertices' dot products with a unit direction.
double tie_slack(const std::vector<Vec3>& pts) {
  double r = 0;
  for (const Vec3& p : pts) r = std::max(r, p.cwiseAbs().sum());
  return 8 * std::numeric_limits<double>::epsilon() * r;
}

/// For random directions (and the coordinate axes, where ties are everywhere), the hull's
/// climbed support from several starts and its scan both reach the maximum over all input
/// points up to a tie; counts the directions checked.
void expect_support_matches(const std::vector<Vec3>& pts, const std::vector<std::uint32_t>& idx,
                            const ConvexHull& hull, std::mt19937& rng, int directions) {
  const VertexSet all{pts.data(), idx.data(), static_cast<std::uint32_t>(idx.size())};
  const double slack = tie_slack(pts);
  std::vector<Vec3> dirs;
  for (int k = 0; k < 3; ++k) {
    dirs.push_back(Vec3::Unit(k));
    dirs.push_back(-Vec3::Unit(k));
  }
  for (int i = 0; i < directions; ++i) dirs.push_back(random_direction(rng));
  std::uniform_int_distribution<std::uint32_t> pick(0, hull.size() - 1);
  for (const Vec3& d : dirs) {
    const double best = dot(d, pts[idx[support_index(all, d)]]);
    const std::uint32_t starts[3] = {0, hull.size() - 1, pick(rng)};
    for (std::uint32_t s : starts) {
      const std::uint32_t h = hull.support(d, s);
      ASSERT_LT(h, hull.size());
      const double got = dot(d, hull.point(h));
      ASSERT_GE(got, best - slack) << "climb from " << s << " stopped short, d = " << d.transpose();
      ASSERT_EQ(hull.point(h), pts[hull.mesh_index(h)]);
    }
    ASSERT_GE(dot(d, hull.point(hull.support_scan(d))), best - slack);
  }
}

/// Edge-graph sanity: symmetric, no self loops or repeats, and Euler's count for the dimension
/// (a triangulated sphere has 3V - 6 edges, a polygon V).
void expect_graph_consistent(const ConvexHull& hull) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (std::uint32_t h = 0; h < hull.size(); ++h)
    for (const std::uint32_t* n = hull.neighbours_begin(h); n != hull.neighbours_end(h); ++n) {
      ASSERT_NE(*n, h);
      ASSERT_TRUE(seen.insert({h, *n}).second) << "repeated edge " << h << "-" << *n;
    }
  for (const auto& [a, b] : seen) ASSERT_TRUE(seen.count({b, a})) << "one-way edge";
  const std::size_t v = hull.size();
  switch (hull.dimension()) {
    case 0:
      EXPECT_EQ(v, 1u);
      EXPECT_EQ(hull.edges(), 0u);
      break;
    case 1:
      EXPECT_EQ(v, 2u);
      EXPECT_EQ(hull.edges(), 1u);
      break;
    case 2:
      EXPECT_GE(v, 3u);
      EXPECT_EQ(hull.edges(), v);
      break;
    default:
      // At least a triangulated sphere's 3V - 6; more where a point inside a facet was taken
      // out and its neighbours joined pairwise.
      EXPECT_GE(v, 4u);
      EXPECT_GE(hull.edges(), 3 * v - 6);
  }
}

void check_cloud(const std::vector<Vec3>& pts, std::mt19937& rng, int directions = kDirections) {
  const std::vector<std::uint32_t> idx = iota_indices(pts.size());
  const ConvexHull hull(pts.data(), idx.data(), static_cast<std::uint32_t>(idx.size()));
  expect_graph_consistent(hull);
  expect_support_matches(pts, idx, hull, rng, directions);
}

TEST(ExactPredicates, SignsAtOneUlp) {
  const Vec3 a(0, 0, 1), b(1, 0, 1), c(0, 1, 1);
  EXPECT_EQ(orient3d_sign(a, b, c, Vec3(0.3, 0.3, 1)), 0);
  EXPECT_EQ(orient3d_sign(a, b, c, Vec3(0.3, 0.3, std::nextafter(1.0, 2.0))), 1);
  EXPECT_EQ(orient3d_sign(a, b, c, Vec3(0.3, 0.3, std::nextafter(1.0, 0.0))), -1);
  // Far from the origin, where the plain determinant's rounding hides a one-ulp offset.
  const double big = 1e6 + 0.1;
  const Vec3 A(big, big, big), B(big + 1, big, big), C(big, big + 1, big);
  EXPECT_EQ(orient3d_sign(A, B, C, Vec3(big + 0.25, big + 0.5, big)), 0);
  EXPECT_EQ(orient3d_sign(A, B, C, Vec3(big + 0.25, big + 0.5, std::nextafter(big, 2 * big))), 1);
  EXPECT_EQ(orient3d_sign(A, B, C, Vec3(big + 0.25, big + 0.5, std::nextafter(big, 0.0))), -1);
  EXPECT_EQ(orient2d_sign(A, B, Vec3(big + 2, big, 0), 0, 1), 0);
  EXPECT_EQ(orient2d_sign(A, B, Vec3(big + 2, std::nextafter(big, 2 * big), 0), 0, 1), 1);
}

TEST(ConvexHull, CubeWithSurfaceAndInteriorPointsKeepsExactlyTheCorners) {
  std::vector<Vec3> pts;
  for (int x = 0; x <= 4; ++x)
    for (int y = 0; y <= 4; ++y)
      for (int z = 0; z <= 4; ++z) pts.emplace_back(0.25 * x, 0.25 * y, 0.25 * z);
  pts.push_back(pts[7]);  // duplicates of an interior and a corner point
  pts.push_back(pts.front());
  const auto idx = iota_indices(pts.size());
  const ConvexHull hull(pts.data(), idx.data(), static_cast<std::uint32_t>(idx.size()));
  EXPECT_EQ(hull.dimension(), 3);
  ASSERT_EQ(hull.size(), 8u);
  for (std::uint32_t h = 0; h < hull.size(); ++h) {
    const Vec3& p = hull.point(h);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(p[k] == 0 || p[k] == 1) << p.transpose();
  }
  expect_graph_consistent(hull);
  std::mt19937 rng(1);
  expect_support_matches(pts, idx, hull, rng, kDirections);
}

TEST(ConvexHull, PointsOneUlpOutsideAFaceAreVerticesOneUlpInsideAreNot) {
  std::vector<Vec3> pts;
  for (int c = 0; c < 8; ++c) pts.emplace_back(c & 1, (c >> 1) & 1, (c >> 2) & 1);
  pts.emplace_back(0.5, 0.5, std::nextafter(1.0, 2.0));   // just above the top face
  pts.emplace_back(0.25, 0.5, std::nextafter(1.0, 0.0));  // just below it
  pts.emplace_back(std::nextafter(1.0, 2.0), 0.5, 0.5);   // just beyond x = 1
  const auto idx = iota_indices(pts.size());
  const ConvexHull hull(pts.data(), idx.data(), static_cast<std::uint32_t>(idx.size()));
  std::set<std::uint32_t> kept;
  for (std::uint32_t h = 0; h < hull.size(); ++h) kept.insert(hull.mesh_index(h));
  EXPECT_EQ(kept.size(), 10u);
  EXPECT_TRUE(kept.count(8));
  EXPECT_FALSE(kept.count(9));
  EXPECT_TRUE(kept.count(10));
  expect_graph_consistent(hull);
}

TEST(ConvexHull, PointsInsideAFacetAreNotVerticesSoNoClimbStallsThere) {
  // A cylinder like the bottles' and links' meshes: two rings and the centres of both caps
  // (the centre first, so a tie makes it part of the initial simplex), and a grid inside a box
  // face. Along the cap's inward normal every neighbour of a centre ties with it; a climb
  // from there must still reach the other cap.
  std::vector<Vec3> pts = {Vec3(0, 0, 0), Vec3(0, 0, 0.008)};
  constexpr int kRing = 24;
  for (int z = 0; z < 2; ++z)
    for (int i = 0; i < kRing; ++i) {
      const double a = 2 * M_PI * i / kRing;
      pts.emplace_back(0.03 * std::cos(a), 0.03 * std::sin(a), 0.008 * z);
    }
  const auto idx = iota_indices(pts.size());
  const ConvexHull hull(pts.data(), idx.data(), static_cast<std::uint32_t>(idx.size()));
  EXPECT_EQ(hull.size(), 2u * kRing);
  for (std::uint32_t h = 0; h < hull.size(); ++h) EXPECT_GE(hull.mesh_index(h), 2u);
  expect_graph_consistent(hull);
  std::mt19937 rng(6);
  for (const Vec3& d : {Vec3(0, 0, 1), Vec3(0, 0, -1)})
    for (std::uint32_t s = 0; s < hull.size(); ++s)
      EXPECT_NEAR(dot(d, hull.point(hull.support(d, s))), d.z() > 0 ? 0.008 : 0.0, 1e-15);
  expect_support_matches(pts, idx, hull, rng, kDirections);

  std::vector<Vec3> box;
  for (int x = 0; x <= 6; ++x)
    for (int y = 0; y <= 6; ++y) box.emplace_back(x, y, 0);  // a 7 x 7 grid on the bottom face
  for (int c = 0; c < 8; ++c) box.emplace_back(6 * (c & 1), 6 * ((c >> 1) & 1), 2 * (c >> 2));
  const auto bidx = iota_indices(box.size());
  const ConvexHull b(box.data(), bidx.data(), static_cast<std::uint32_t>(bidx.size()));
  EXPECT_EQ(b.size(), 8u);
  expect_graph_consistent(b);
  expect_support_matches(box, bidx, b, rng, kDirections);
}

TEST(ConvexHull, CoplanarSetIsAPolygon) {
  // Exactly coplanar: z = x + 2y with small integers; a 5 x 5 grid and repeats.
  std::vector<Vec3> pts;
  for (int x = 0; x < 5; ++x)
    for (int y = 0; y < 5; ++y) pts.emplace_back(x, y, x + 2 * y);
  pts.push_back(pts[12]);
  pts.push_back(pts[24]);
  const auto idx = iota_indices(pts.size());
  const ConvexHull hull(pts.data(), idx.data(), static_cast<std::uint32_t>(idx.size()));
  EXPECT_EQ(hull.dimension(), 2);
  EXPECT_EQ(hull.size(), 4u);  // the grid's corners; edge points are collinear, dropped
  std::mt19937 rng(2);
  expect_graph_consistent(hull);
  expect_support_matches(pts, idx, hull, rng, kDirections);
  // A vertical plane (x = 1): the projection must not drop the only varying axes.
  std::vector<Vec3> wall;
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) wall.emplace_back(1, u(rng), u(rng));
  const auto widx = iota_indices(wall.size());
  const ConvexHull w(wall.data(), widx.data(), static_cast<std::uint32_t>(widx.size()));
  EXPECT_EQ(w.dimension(), 2);
  expect_graph_consistent(w);
  expect_support_matches(wall, widx, w, rng, kDirections);
}

TEST(ConvexHull, CollinearAndSinglePointSets) {
  std::vector<Vec3> line;
  for (int t : {3, -2, 7, 0, 7, 5, -2}) line.emplace_back(t, 2 * t, 3 * t);
  const auto idx = iota_indices(line.size());
  const ConvexHull hull(line.data(), idx.data(), static_cast<std::uint32_t>(idx.size()));
  EXPECT_EQ(hull.dimension(), 1);
  ASSERT_EQ(hull.size(), 2u);
  std::set<double> ends = {hull.point(0).x(), hull.point(1).x()};
  EXPECT_EQ(ends, (std::set<double>{-2, 7}));
  std::mt19937 rng(3);
  expect_graph_consistent(hull);
  expect_support_matches(line, idx, hull, rng, kDirections);

  const std::vector<Vec3> same(5, Vec3(0.1, -0.2, 0.3));
  const auto sidx = iota_indices(same.size());
  const ConvexHull one(same.data(), sidx.data(), static_cast<std::uint32_t>(sidx.size()));
  EXPECT_EQ(one.dimension(), 0);
  EXPECT_EQ(one.size(), 1u);
  EXPECT_EQ(one.support(Vec3(1, 2, 3), 0), 0u);
  const ConvexHull single(same.data(), sidx.data(), 1);
  EXPECT_EQ(single.size(), 1u);
}

TEST(ConvexHull, RandomCloudsIncludingNearlyFlatOnes) {
  std::mt19937 rng(4);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 5 + trial * 37;
    // Spheres (every point a vertex), Gaussian blobs (few are), and slabs 1e-12 thick, which
    // are flat to rounding once rotated: only exact signs keep them consistent.
    const double flat = trial % 3 == 2 ? 1e-12 : 1.0;
    const Isometry3 X = testing::random_pose(rng, 1.0);
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i) {
      Vec3 p(g(rng), g(rng), flat * g(rng));
      if (trial % 3 == 0) p.normalize();
      pts.push_back(X * p);
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    check_cloud(pts, rng, 100);
  }
}

TEST(ConvexHull, RealRobotAndSceneMeshesAndTheirDecompositionNodes) {
  std::mt19937 rng(5);
  for (const char* name : {"tables", "dexterity_board"}) {
    const Scene scene = load_scene(std::string(ATTACHE_SOURCE_DIR) + "/scenes/" + name + ".yaml");
    std::vector<const TriangleMesh*> meshes;
    for (const auto& link : scene.robot->links()) meshes.push_back(&link.collision_L);
    for (const auto& o : scene.statics) meshes.push_back(&o.mesh_O);
    for (const auto& o : scene.movables) meshes.push_back(&o.mesh_O);
    int nodes = 0;
    for (const TriangleMesh* m : meshes) {
      if (m->empty()) continue;
      const DistanceMesh dm(std::make_shared<const TriangleMesh>(*m));
      // Every node down to the leaves: the sets GJK actually runs on.
      std::vector<const DecompositionNode*> level = {&dm.root()};
      for (int depth = 0; !level.empty(); ++depth) {
        std::vector<const DecompositionNode*> next;
        for (const DecompositionNode* n : level) {
          const ConvexHull hull(m->vertices().data(), n->vertices.data(),
                                static_cast<std::uint32_t>(n->vertices.size()));
          SCOPED_TRACE(std::string(name) + ": node of " + std::to_string(n->vertices.size()));
          expect_graph_consistent(hull);
          expect_support_matches(m->vertices(), n->vertices, hull, rng, 12);
          ++nodes;
          if (n->triangles.size() >= 2)
            for (int c = 0; c < 2; ++c) next.push_back(n->child(c, *m));
        }
        level = std::move(next);
      }
    }
    EXPECT_GT(nodes, 20) << name;
  }
}

}  // namespace
}  // namespace attache::proximity
