// Triangle–triangle distance: the fast certified routine against the 6 point–triangle + 9
// segment–segment reference, on random, degenerate, coplanar and (nearly) parallel inputs,
// plus the PQP TriDist regression (GammaUNC/PQP issue 4).
#include "proximity/triangle_distance.h"

#include <gtest/gtest.h>

#include <random>

#include "test_shapes.h"

namespace attache::proximity {
namespace {

double point_triangle_distance(const Vec3& x, const TriangleCorners& t) {
  return (closest_point_on_triangle(x, t.v[0], t.v[1], t.v[2]) - x).norm();
}

double size_of(const TriangleCorners& a, const TriangleCorners& b) {
  double s = 0;
  for (const auto* t : {&a, &b})
    for (int i = 0; i < 3; ++i) s = std::max(s, (t->v[i] - t->v[(i + 1) % 3]).norm());
  return std::max(s, 1.0);
}

/// Checks fast against reference and that the returned points lie on the triangles.
/// `point_tol`: slivers define their plane only to ~eps_mach * length / width, so a point "on" a
/// sliver is checked (by a routine with the same conditioning) with a looser tolerance.
void expect_agree(const TriangleCorners& a, const TriangleCorners& b, double rel_tol = 1e-9,
                  double point_tol = 1e-9) {
  const TriangleDistance fast = triangle_distance(a, b);
  const TriangleDistance ref = triangle_distance_brute_force(a, b);
  const double tol = rel_tol * size_of(a, b);
  ASSERT_NEAR(fast.distance, ref.distance, tol);
  EXPECT_NEAR((fast.q - fast.p).norm(), fast.distance, tol);
  EXPECT_LE(point_triangle_distance(fast.p, a), point_tol * size_of(a, b));
  EXPECT_LE(point_triangle_distance(fast.q, b), point_tol * size_of(a, b));
  EXPECT_EQ(fast.intersecting, fast.distance == 0);
}

TriangleCorners random_triangle(std::mt19937& rng, double extent, const Vec3& offset) {
  std::uniform_real_distribution<double> u(-extent, extent);
  TriangleCorners t;
  for (Vec3& v : t.v) v = offset + Vec3(u(rng), u(rng), u(rng));
  return t;
}

TEST(SegmentSegment, ParallelOverlappingSegmentsGiveTheirGap) {
  const ClosestPair c = segment_segment(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 0.3, 0),
                                        Vec3(2, 0.3, 0));
  EXPECT_NEAR(std::sqrt(c.distance_squared), 0.3, 1e-15);
}

TEST(SegmentSegment, NearlyParallelNeverJumpsToAWrongEndpoint) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p0(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
    const double angle = std::pow(10.0, -2 - 14 * std::abs(u(rng)));
    const Vec3 axis = d.unitOrthogonal();
    const Vec3 d2 = Eigen::AngleAxisd(angle, axis) * d;
    const Vec3 q0 = p0 + 0.5 * d + 1e-3 * u(rng) * axis + 1e-3 * u(rng) * d.cross(axis);
    const Vec3 q1 = q0 + u(rng) * d2;
    const ClosestPair fast = segment_segment(p0, p0 + d, q0, q1);
    // Dense samples of the first segment against the exact point–segment distance: an upper
    // bound (to sampling accuracy) that a wrong endpoint jump would exceed.
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 200; ++k) {
      const Vec3 x = p0 + (k / 200.0) * d;
      best = std::min(best, (closest_point_on_segment(x, q0, q1) - x).norm());
    }
    for (const Vec3& x : {q0, q1})
      best = std::min(best, (closest_point_on_segment(x, p0, p0 + d) - x).norm());
    EXPECT_LE(std::sqrt(fast.distance_squared), best + 1e-12);
  }
}

TEST(TriangleDistance, PqpIssue4NearlyParallelEdgesRegression) {
  // Triangles from GammaUNC/PQP issue 4, where TriDist returns a wrong distance: the corner
  // S[2] lies 1.8e-12 in front of T's face; the edges S[1]S[2] and T[1]T[2] are orthogonal
  // and T's edges are parallel to the coordinate axes, which trips SegPoints' parallel branch.
  const TriangleCorners s{{Vec3(8000.0000000000036, 6817.7672478170962, 571.00166381103077),
                           Vec3(7500.0000000000009, 6817.7672478170962, 571.00166381103077),
                           Vec3(7500.0000000000009, 6327.6345143037688, 571.00166381103077)}};
  const TriangleCorners t{{Vec3(8000.0000000000009, 6327.6345143037670, 88.336618780016408),
                           Vec3(7500.0, 6327.6345143037670, 88.336618780016408),
                           Vec3(7500.0, 6327.6345143037670, 1015.9309593449836)}};
  const TriangleDistance d = triangle_distance(s, t);
  const double expected = 6327.6345143037688 - 6327.6345143037670;  // the y gap
  EXPECT_NEAR(d.distance, expected, 1e-9);
  EXPECT_NEAR(triangle_distance_brute_force(s, t).distance, expected, 1e-9);
  // Same pair with both triangles moved near the origin (no large-coordinate rounding).
  TriangleCorners s0 = s, t0 = t;
  for (auto* tri : {&s0, &t0})
    for (Vec3& v : tri->v) v -= Vec3(7500, 6327, 571);
  EXPECT_NEAR(triangle_distance(s0, t0).distance, triangle_distance_brute_force(s0, t0).distance,
              1e-9);
}

TEST(TriangleDistance, AgreesWithReferenceOnRandomPairs) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> off(-1.5, 1.5);
  for (int i = 0; i < 100000; ++i) {
    const TriangleCorners a = random_triangle(rng, 1, Vec3::Zero());
    const TriangleCorners b = random_triangle(rng, 1, Vec3(off(rng), off(rng), off(rng)));
    expect_agree(a, b);
  }
}

TEST(TriangleDistance, AgreesOnDegenerateAndSliverTriangles) {
  std::mt19937 rng(2);
  const TriangleMesh soup_a = testing::make_degenerate_soup(rng, 400, 1);
  const TriangleMesh soup_b = testing::make_degenerate_soup(rng, 400, 1);
  for (std::size_t i = 0; i < soup_a.num_triangles(); ++i)
    for (std::size_t j = 0; j < soup_b.num_triangles(); j += 7) {
      const TriangleCorners a{{soup_a.corner(i, 0), soup_a.corner(i, 1), soup_a.corner(i, 2)}};
      const TriangleCorners b{{soup_b.corner(j, 0), soup_b.corner(j, 1), soup_b.corner(j, 2)}};
      expect_agree(a, b, 1e-9, 1e-8);
    }
  // Point-like triangles.
  const TriangleCorners p{{Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(0, 0, 1)}};
  const TriangleCorners q{{Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(0, 1, 0)}};
  EXPECT_NEAR(triangle_distance(p, q).distance, 1.0, 1e-15);
  expect_agree(p, q);
}

TEST(TriangleDistance, CoplanarAndParallelConfigurations) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 20000; ++i) {
    // Coplanar (z = 0) triangles, overlapping or apart, then a random common rigid motion.
    TriangleCorners a, b;
    for (Vec3& v : a.v) v = Vec3(u(rng), u(rng), 0);
    for (Vec3& v : b.v) v = Vec3(u(rng) + 1.5 * u(rng), u(rng), 0);
    if (i % 2) {
      // Parallel planes a tiny or small distance apart.
      const double gap = std::pow(10.0, -12 * std::abs(u(rng)));
      for (Vec3& v : b.v) v.z() = gap;
    }
    const Isometry3 X = testing::random_pose(rng, 2);
    for (auto* t : {&a, &b})
      for (Vec3& v : t->v) v = X * v;
    expect_agree(a, b);
  }
  // Edge-to-edge parallel: two triangles sharing a parallel edge direction, offset.
  for (int i = 0; i < 20000; ++i) {
    const double angle = i % 3 == 0 ? 0.0 : std::pow(10.0, -3 - 12 * std::abs(u(rng)));
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Vec3(u(rng), u(rng), u(rng)).normalized())
                                  .toRotationMatrix();
    const TriangleCorners a{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, -1, u(rng))}};
    const Vec3 off(u(rng), 1e-3 * u(rng), 1e-3 * std::abs(u(rng)));
    TriangleCorners b{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.6, 1, u(rng))}};
    for (Vec3& v : b.v) v = R * v + off;
    expect_agree(a, b);
  }
}

TEST(TriangleDistance, PiercingTrianglesIntersect) {
  const TriangleCorners a{{Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(0, 1, 0)}};
  const TriangleCorners b{{Vec3(0, 0, -1), Vec3(0.1, 0, 1), Vec3(0, 0.1, 1)}};
  const TriangleDistance d = triangle_distance(a, b);
  EXPECT_TRUE(d.intersecting);
  EXPECT_EQ(d.distance, 0);
  EXPECT_TRUE(triangles_intersect(a, b));
  EXPECT_LE(point_triangle_distance(d.p, a), 1e-12);
  EXPECT_LE(point_triangle_distance(d.p, b), 1e-12);
}

}  // namespace
}  // namespace attache::proximity
