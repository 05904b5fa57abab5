#pragma once
// Indexed triangle meshes: the geometry every module shares.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace attache {

using Vec3 = Eigen::Vector3d;
/// Rigid transforms. Names carry frames: X_WB is the pose of frame B in world W.
using Isometry3 = Eigen::Isometry3d;

/// Axis-aligned bounding box. An empty box has min > max.
struct Aabb {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  bool empty() const { return (min.array() > max.array()).any(); }
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    if (b.empty()) return;
    extend(b.min);
    extend(b.max);
  }
  Vec3 center() const { return 0.5 * (min + max); }
  Vec3 extent() const { return max - min; }
  /// Euclidean distance between two boxes (0 if they overlap). Both must be non-empty.
  double distance(const Aabb& b) const {
    const Vec3 gap = (b.min - max).cwiseMax(min - b.max).cwiseMax(Vec3::Zero());
    return gap.norm();
  }
  /// The box of this box's eight corners under X (a conservative bound of the moved contents).
  Aabb transformed(const Isometry3& X) const;
};

/// Vertex indices of one triangle, counter-clockwise seen from outside for closed meshes.
using Triangle = std::array<std::uint32_t, 3>;

/// A triangle soup with shared vertices. Value type; cheap to move. Frame: the mesh's own (M).
class TriangleMesh {
 public:
  TriangleMesh() = default;
  /// Precondition: every index < vertices.size().
  TriangleMesh(std::vector<Vec3> vertices, std::vector<Triangle> triangles);

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  std::size_t num_vertices() const { return vertices_.size(); }
  std::size_t num_triangles() const { return triangles_.size(); }
  bool empty() const { return triangles_.empty(); }

  /// Corner k (0..2) of triangle t.
  const Vec3& corner(std::size_t t, int k) const { return vertices_[triangles_[t][k]]; }

  Aabb aabb() const;
  /// Copy with every vertex mapped by X_NM (this mesh's frame M into frame N).
  TriangleMesh transformed(const Isometry3& X_NM) const;
  /// Appends `other` (given in frame B) mapped into this mesh's frame by X_MB.
  void append(const TriangleMesh& other, const Isometry3& X_MB = Isometry3::Identity());
  /// Scales every vertex component-wise about the origin.
  void scale(const Vec3& s);

  /// True iff every undirected edge is shared by exactly two triangles (a closed 2-manifold edge
  /// structure). Vertices are compared by index; call merge_vertices() first for STL-like soups.
  bool is_closed() const;
  /// Welds vertices closer than `tolerance` (grid-hashed, O(n)). Returns the number removed.
  std::size_t merge_vertices(double tolerance = 1e-9);
  /// Removes triangles with repeated indices or zero area. Returns the number removed.
  std::size_t remove_degenerate_triangles(double area_tolerance = 0.0);
  /// Signed volume (positive for outward-oriented closed meshes).
  double signed_volume() const;
  double surface_area() const;

 private:
  std::vector<Vec3> vertices_;
  std::vector<Triangle> triangles_;
};

}  // namespace attache
