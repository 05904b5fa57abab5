#include <gtest/gtest.h>

#include "core/mesh.h"
#include "core/primitives.h"

namespace attache {
namespace {

TEST(Aabb, EmptyExtendAndDistance) {
  Aabb box;
  EXPECT_TRUE(box.empty());
  box.extend(Aabb());  // extending by an empty box changes nothing
  EXPECT_TRUE(box.empty());
  box.extend(Vec3(1, 2, 3));
  EXPECT_FALSE(box.empty());
  box.extend(Vec3(-1, 0, 5));
  EXPECT_TRUE(box.min.isApprox(Vec3(-1, 0, 3)));
  EXPECT_TRUE(box.max.isApprox(Vec3(1, 2, 5)));
  EXPECT_TRUE(box.center().isApprox(Vec3(0, 1, 4)));
  EXPECT_TRUE(box.extent().isApprox(Vec3(2, 2, 2)));

  Aabb other;
  other.extend(Vec3(4, 6, 3));
  other.extend(Vec3(5, 7, 4));
  EXPECT_NEAR(box.distance(other), 5.0, 1e-12);  // gap (3, 4, 0)
  EXPECT_NEAR(other.distance(box), 5.0, 1e-12);
  EXPECT_EQ(box.distance(box), 0.0);
}

TEST(Aabb, TransformedBoundsTheMovedCorners) {
  Aabb box;
  box.extend(Vec3(-1, -1, -1));
  box.extend(Vec3(1, 1, 1));
  Isometry3 X = Isometry3::Identity();
  X.linear() = Eigen::AngleAxisd(0.25 * 3.14159265358979323846, Vec3::UnitZ()).toRotationMatrix();
  X.translation() = Vec3(10, 0, 0);
  const Aabb moved = box.transformed(X);
  EXPECT_NEAR(moved.max.x(), 10 + std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(moved.min.y(), -std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(moved.max.z(), 1.0, 1e-12);
  EXPECT_TRUE(Aabb().transformed(X).empty());
}

TEST(TriangleMesh, TransformAppendScale) {
  const TriangleMesh box = make_box(Vec3(1, 1, 1));
  Isometry3 X = Isometry3::Identity();
  X.translation() = Vec3(3, 0, 0);
  TriangleMesh m = box;
  m.append(box, X);
  EXPECT_EQ(m.num_triangles(), 24u);
  EXPECT_EQ(m.num_vertices(), 16u);
  EXPECT_NEAR(m.aabb().max.x(), 3.5, 1e-12);
  EXPECT_NEAR(m.signed_volume(), 2.0, 1e-12);
  // Appended indices refer to the appended vertices.
  EXPECT_TRUE(m.corner(12, 0).isApprox(X * box.corner(0, 0)));

  m.scale(Vec3(2, 1, 0.5));
  EXPECT_NEAR(m.signed_volume(), 2.0, 1e-12);
  EXPECT_NEAR(m.aabb().max.x(), 7.0, 1e-12);
  const TriangleMesh moved = box.transformed(X);
  EXPECT_TRUE(moved.aabb().center().isApprox(Vec3(3, 0, 0)));
  EXPECT_NEAR(moved.surface_area(), 6.0, 1e-12);
}

TEST(TriangleMesh, ClosednessNeedsEveryEdgeTwice) {
  EXPECT_FALSE(TriangleMesh().is_closed());
  TriangleMesh box = make_box(Vec3(1, 1, 1));
  EXPECT_TRUE(box.is_closed());
  // Drop one triangle: a hole.
  std::vector<Triangle> t = box.triangles();
  t.pop_back();
  EXPECT_FALSE(TriangleMesh(box.vertices(), t).is_closed());
}

TEST(TriangleMesh, MergeVerticesWeldsSoupsIncludingAcrossGridCells) {
  // The box as an unshared soup, corners jittered below the tolerance.
  const TriangleMesh box = make_box(Vec3(1, 1, 1));
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  for (std::size_t i = 0; i < box.num_triangles(); ++i) {
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      tri[k] = static_cast<std::uint32_t>(v.size());
      v.push_back(box.corner(i, k) + Vec3::Constant(1e-7 * ((i + k) % 3)));
    }
    t.push_back(tri);
  }
  TriangleMesh soup(v, t);
  EXPECT_FALSE(soup.is_closed());
  EXPECT_EQ(soup.merge_vertices(1e-6), 36u - 8u);
  EXPECT_EQ(soup.num_vertices(), 8u);
  EXPECT_TRUE(soup.is_closed());
  EXPECT_NEAR(soup.signed_volume(), 1.0, 1e-5);

  // Two points straddling a cell boundary still merge; far points do not.
  TriangleMesh pair({Vec3(-1e-10, 0, 0), Vec3(1e-10, 0, 0), Vec3(1, 0, 0)}, {});
  EXPECT_EQ(pair.merge_vertices(1e-9), 1u);
  EXPECT_EQ(pair.num_vertices(), 2u);
}

TEST(TriangleMesh, RemoveDegenerateTriangles) {
  TriangleMesh m({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(2, 0, 0)},
                 {{0, 1, 2}, {0, 0, 1}, {0, 1, 3}});  // good, repeated index, collinear
  EXPECT_EQ(m.remove_degenerate_triangles(), 2u);
  ASSERT_EQ(m.num_triangles(), 1u);
  EXPECT_NEAR(m.surface_area(), 0.5, 1e-12);
}

}  // namespace
}  // namespace attache
