#pragma once
// The convex hull of a set of mesh vertices as GJK needs it: the hull's vertices (packed, with
// the mesh index of each) and its edge graph, for support mapping by hill climbing. On a convex
// polytope's edge graph every local maximum of d·v is a global one, so a climb from any vertex
// ends at a support vertex; warm-started from the previous support vertex (GJK's consecutive
// directions are close) it takes a few steps instead of a scan over every vertex.
//
// Built with exact orientation signs (exact_predicates.h), so the vertex set contains every
// extreme point of the input and the graph is the edge graph of a triangulation of the real
// hull's boundary: a point is left out only if it lies in the hull (also exactly on its
// boundary), and a climb is then exact up to rounding of the dot products themselves
// (floating-point ties). Degenerate inputs: coplanar sets give the convex polygon (a cycle),
// collinear sets the two end points, a single (repeated) point one vertex.

#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace attache::proximity {

class ConvexHull {
 public:
  /// Hull of vertices[indices[i]], i < count. Preconditions: count > 0, finite coordinates.
  /// O(n log n) expected (Quickhull).
  ConvexHull(const Vec3* vertices, const std::uint32_t* indices, std::uint32_t count);

  /// Affine dimension of the input: 0 point, 1 segment, 2 polygon, 3 polytope.
  int dimension() const { return dimension_; }
  /// Number of hull vertices (>= 1).
  std::uint32_t size() const { return static_cast<std::uint32_t>(points_.size()); }
  /// Position of hull vertex h (mesh frame) and its index into the mesh's vertex array. Hull
  /// vertices keep the order they had in the input.
  const Vec3& point(std::uint32_t h) const { return points_[h]; }
  std::uint32_t mesh_index(std::uint32_t h) const { return mesh_index_[h]; }
  /// Hull vertices adjacent to h along a hull edge: [neighbours_begin(h), neighbours_end(h)).
  const std::uint32_t* neighbours_begin(std::uint32_t h) const {
    return adjacency_.data() + offsets_[h];
  }
  const std::uint32_t* neighbours_end(std::uint32_t h) const {
    return adjacency_.data() + offsets_[h + 1];
  }
  /// Number of (undirected) hull edges.
  std::size_t edges() const { return adjacency_.size() / 2; }

  /// Pass as `start` to support() when there is no previous answer.
  static constexpr std::uint32_t kColdStart = 0xffffffffu;

  /// A hull vertex maximising d·v, found by hill climbing from `start` (the previous answer for
  /// a nearby direction is a good start; kColdStart or any value >= size() starts from the
  /// support of the nearest of 26 precomputed cube directions), or by a scan when the hull is
  /// small. Of several tied vertices it returns the first in input order, as a scan would (up to
  /// plateaus of more than 64 vertices). Pure; const and thread-safe.
  std::uint32_t support(const Vec3& d, std::uint32_t start) const;
  /// The same by scanning every hull vertex (reference for tests and small hulls).
  std::uint32_t support_scan(const Vec3& d) const;

 private:
  void build_polytope(const std::vector<Vec3>& p, const std::uint32_t* indices,
                      const std::uint32_t (&simplex)[4]);
  void build_polygon(const std::vector<Vec3>& p, const std::uint32_t* indices, int drop_axis);
  /// Keeps the input points `used` as the hull vertices (in input order) with the edges
  /// `edge_list` (pairs of input positions).
  void finish(const std::vector<Vec3>& p, const std::uint32_t* indices,
              std::vector<std::uint32_t> used,
              const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edge_list);

  int dimension_ = 0;
  std::vector<Vec3> points_;
  std::vector<std::uint32_t> mesh_index_;
  std::vector<double> xs_, ys_, zs_;  ///< points_ again, one array per coordinate, for scans
  /// Support along the 26 directions (s_x, s_y, s_z), s in {-1, 0, 1}, not all 0, indexed by
  /// 9 (s_x + 1) + 3 (s_y + 1) + (s_z + 1) (entry 13 unused): a cold climb starts from the
  /// entry of the direction nearest to its own, a step or two from the answer.
  std::uint32_t start_[27] = {};
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> adjacency_;
  /// adjacency_ again with each neighbour's coordinates inline: a climb step reads one
  /// contiguous run instead of chasing an index per neighbour.
  struct Neighbour {
    double x, y, z;
    std::uint32_t h;
  };
  std::vector<Neighbour> neighbours_;
};

}  // namespace attache::proximity
