#include <gtest/gtest.h>

#include <cmath>

#include "core/primitives.h"

namespace attache {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Every primitive must be a closed, outward-oriented surface: edges shared by exactly two
/// triangles, consistent winding (each directed edge used once), positive volume.
void expect_closed_outward(const TriangleMesh& m) {
  EXPECT_TRUE(m.is_closed());
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const Triangle& t : m.triangles())
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "directed edge used twice: inconsistent winding";
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
  }
  TriangleMesh copy = m;
  EXPECT_EQ(copy.remove_degenerate_triangles(), 0u);
  EXPECT_GT(m.signed_volume(), 0.0);
}

TEST(Primitives, BoxHasTwelveTrianglesAndExactVolume) {
  const TriangleMesh box = make_box(Vec3(0.2, 0.4, 0.6));
  EXPECT_EQ(box.num_triangles(), 12u);
  EXPECT_EQ(box.num_vertices(), 8u);
  expect_closed_outward(box);
  EXPECT_NEAR(box.signed_volume(), 0.2 * 0.4 * 0.6, 1e-12);
  EXPECT_NEAR(box.surface_area(), 2 * (0.08 + 0.12 + 0.24), 1e-12);
  const Aabb b = box.aabb();
  EXPECT_TRUE(b.min.isApprox(Vec3(-0.1, -0.2, -0.3)));
  EXPECT_TRUE(b.max.isApprox(Vec3(0.1, 0.2, 0.3)));
}

TEST(Primitives, CylinderCountsAndVolume) {
  for (int segments : {3, 8, 32, 100}) {
    const double r = 0.05, h = 0.3;
    const TriangleMesh c = make_cylinder(r, h, segments);
    EXPECT_EQ(c.num_triangles(), 4u * segments);
    expect_closed_outward(c);
    // Inscribed polygon prism: exact volume of the tessellation.
    const double polygon = 0.5 * segments * r * r * std::sin(2 * kPi / segments);
    EXPECT_NEAR(c.signed_volume(), polygon * h, 1e-12);
    const Aabb b = c.aabb();
    EXPECT_NEAR(b.min.z(), -h / 2, 1e-15);
    EXPECT_NEAR(b.max.z(), h / 2, 1e-15);
    EXPECT_NEAR(b.max.x(), r, 1e-15);
  }
  // Fine tessellations converge to the analytic volume.
  EXPECT_NEAR(make_cylinder(0.1, 1.0, 256).signed_volume(), kPi * 0.01, 2e-4 * kPi * 0.01);
}

TEST(Primitives, SphereCountsAndVolume) {
  for (auto [segments, rings] : {std::pair{3, 2}, {8, 4}, {16, 9}, {64, 32}}) {
    const TriangleMesh s = make_sphere(0.5, segments, rings);
    EXPECT_EQ(s.num_triangles(), 2u * segments * (rings - 1));
    EXPECT_EQ(s.num_vertices(), 2u + static_cast<std::size_t>(segments) * (rings - 1));
    expect_closed_outward(s);
    for (const Vec3& v : s.vertices()) EXPECT_NEAR(v.norm(), 0.5, 1e-12);
  }
  const double analytic = 4.0 / 3.0 * kPi * 0.125;
  EXPECT_NEAR(make_sphere(0.5, 128, 64).signed_volume(), analytic, 2e-3 * analytic);
}

TEST(Primitives, CapsuleCountsAndVolume) {
  for (auto [segments, rings] : {std::pair{3, 1}, {8, 2}, {24, 6}}) {
    const TriangleMesh c = make_capsule(0.1, 0.4, segments, rings);
    EXPECT_EQ(c.num_triangles(), 4u * segments * rings);
    expect_closed_outward(c);
    const Aabb b = c.aabb();
    EXPECT_NEAR(b.min.z(), -0.3, 1e-12);
    EXPECT_NEAR(b.max.z(), 0.3, 1e-12);
  }
  const double analytic = kPi * 0.01 * 0.4 + 4.0 / 3.0 * kPi * 0.001;
  EXPECT_NEAR(make_capsule(0.1, 0.4, 128, 32).signed_volume(), analytic, 2e-3 * analytic);
}

TEST(Primitives, MergedPrimitivesStayClosed) {
  // Two shells in one mesh (how URDF links merge their collision elements).
  TriangleMesh m = make_box(Vec3(1, 1, 1));
  Isometry3 X = Isometry3::Identity();
  X.translation() = Vec3(2, 0, 0);
  m.append(make_sphere(0.3, 12, 6), X);
  EXPECT_EQ(m.num_triangles(), 12u + 2u * 12 * 5);
  EXPECT_TRUE(m.is_closed());
  EXPECT_EQ(m.merge_vertices(1e-9), 0u);
  EXPECT_TRUE(m.is_closed());
  EXPECT_NEAR(m.signed_volume(), 1.0 + make_sphere(0.3, 12, 6).signed_volume(), 1e-12);
}

TEST(Primitives, TransformPreservesVolumeAndOrientation) {
  const TriangleMesh c = make_cylinder(0.2, 0.5, 20);
  Isometry3 X = Isometry3::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Vec3(5, -3, 2);
  EXPECT_NEAR(c.transformed(X).signed_volume(), c.signed_volume(), 1e-12);
}

}  // namespace
}  // namespace attache
