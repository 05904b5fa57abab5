#pragma once
// A mesh prepared for proximity queries: the triangle mesh plus a decomposition tree (paper §IV,
// stage 3) whose nodes are built lazily, the first time a query needs to split them, and then
// kept (the "per-mesh cache"), and the convex hulls GJK climbs, built on first use per node.
// With the cache disabled (MeshDistanceOptions::use_cache = false) queries split on the fly in
// per-thread scratch and keep only the root's hull (the paper's GJK on the meshes' hulls).

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "core/mesh.h"
#include "proximity/convex_hull.h"

namespace attache::proximity {

/// One cell of the decomposition: a subset of the mesh's triangles and the vertices they use.
/// Immutable once published; children are created on first use under a once_flag, so concurrent
/// queries may descend the same tree.
struct DecompositionNode {
  std::vector<std::uint32_t> triangles;
  std::vector<std::uint32_t> vertices;  ///< unique vertex indices used by `triangles`
  Aabb box;                             ///< in the mesh frame
  Vec3 center = Vec3::Zero();           ///< box centre; bounding sphere centre
  double radius = 0;                    ///< bounding sphere radius about `center`

  /// The two halves (split at the median centroid along the longest box axis), built on first
  /// call. Precondition: triangles.size() >= 2. Thread-safe.
  const DecompositionNode* child(int i, const TriangleMesh& mesh) const;
  /// Number of nodes below (and including) this one that exist now.
  std::size_t built_nodes() const;
  /// Convex hull of `vertices`, built on first call (GJK's support mapping climbs it); null for
  /// nodes so small that scanning their vertices is as fast. Thread-safe.
  const ConvexHull* hull(const TriangleMesh& mesh) const;

 private:
  mutable std::once_flag hull_once_;
  mutable std::unique_ptr<ConvexHull> hull_;
  mutable std::once_flag split_once_;
  mutable std::atomic<bool> split_done_{false};
  mutable std::unique_ptr<DecompositionNode> children_[2];
};

/// Immutable shared geometry. All methods are const and thread-safe.
class DistanceMesh {
 public:
  /// Precondition: mesh_M non-null. Degenerate triangles are kept (they are valid geometry).
  explicit DistanceMesh(std::shared_ptr<const TriangleMesh> mesh_M);

  const TriangleMesh& mesh() const { return *mesh_; }
  const std::shared_ptr<const TriangleMesh>& mesh_ptr() const { return mesh_; }
  /// Root of the decomposition tree (all triangles and vertices).
  const DecompositionNode& root() const { return root_; }
  const Aabb& aabb() const { return root_.box; }
  /// One triangle using vertex v (-1 if none): turns GJK's vertex witnesses into triangle pairs.
  int triangle_of_vertex(std::uint32_t v) const { return vertex_triangle_[v]; }
  /// Nodes of the lazily built cache that exist now (1 = only the root).
  std::size_t cached_nodes() const { return root_.built_nodes(); }
  /// What warm_cache() builds: the nodes and hulls queries can reach, within a budget.
  struct WarmLimits {
    /// Splitting stops once the tree holds this many triangle and vertex indices (it may pass
    /// it by one split), so a huge mesh gets its upper levels and stays lazy below.
    std::size_t max_indices = std::numeric_limits<std::size_t>::max();
    /// Nodes of at most this many triangles are not split (MeshDistanceOptions::leaf_triangles:
    /// queries resolve them triangle by triangle).
    std::uint32_t leaf_triangles = 4;
    /// Nodes of more vertices get no hull (MeshDistanceOptions::gjk_max_vertices: queries never
    /// run GJK on them).
    std::uint32_t hull_max_vertices = 256;
  };
  /// Builds the cache ahead of the queries: the decomposition breadth-first from the root, each
  /// node with its hull, so that a query never pays for a node's first use. `should_stop`, if
  /// given, is polled every few hundred nodes; what is not built stays lazy. Returns the indices
  /// the tree holds. Queries answer the same warm or cold. Thread-safe (the nodes' once_flags);
  /// idempotent.
  std::size_t warm_cache(const WarmLimits& limits,
                         const std::function<bool()>& should_stop = nullptr) const;

 private:
  std::shared_ptr<const TriangleMesh> mesh_;
  DecompositionNode root_;
  std::vector<int> vertex_triangle_;
};

/// Box, centre and radius of a vertex subset (shared by the cached and the scratch splits).
void bound_vertices(const TriangleMesh& mesh, const std::uint32_t* vertices, std::size_t count,
                    Aabb& box, Vec3& center, double& radius);

/// Longest axis of `box` (0, 1 or 2).
int longest_axis(const Aabb& box);

/// Reorders triangles[0, n) so that the first n/2 have centroids not above the others along
/// `axis` (median split; deterministic).
void median_split(const TriangleMesh& mesh, std::uint32_t* triangles, std::size_t n, int axis);

}  // namespace attache::proximity
