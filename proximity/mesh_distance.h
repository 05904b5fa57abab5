#pragma once
// Distance between two closed, possibly non-convex triangle meshes under rigid transforms
// (paper §IV): GJK on the vertex hulls (stage 1), spatial hashing of the primitives left in the
// slab between the hulls (stage 2), and adaptive decomposition with pruning when the hulls
// overlap (stage 3). Three query modes: exact, bounded ("is the distance >= d?") and certified
// lower bound within a tolerance. Algorithm and guarantees: docs/proximity.md.

#include <cstdint>
#include <limits>
#include <memory>

#include "core/mesh.h"
#include "proximity/distance_mesh.h"

namespace attache::proximity {

enum class QueryMode {
  Exact,       ///< the distance, closest points and triangles
  Bounded,     ///< is distance >= threshold? early exit either way
  LowerBound,  ///< a certified L with L <= distance <= L + tolerance
};

struct QueryRequest {
  QueryMode mode = QueryMode::Exact;
  double threshold = 0;  ///< Bounded: the d of "distance >= d?" [m]
  double tolerance = 0;  ///< LowerBound: epsilon >= 0 [m]
  /// Exact/LowerBound: the caller only cares about distances below `cutoff` (e.g. the best
  /// distance of other pairs so far). Parts of the meshes certified to be >= cutoff are pruned,
  /// and when no real pair closer than `cutoff` exists the result says `beyond_cutoff`.
  /// Ignored by Bounded (its threshold plays this role). Default: no cutoff.
  double cutoff = std::numeric_limits<double>::infinity();

  static QueryRequest exact() { return {}; }
  static QueryRequest bounded(double d) { return {QueryMode::Bounded, d, 0}; }
  static QueryRequest lower_bound(double eps) { return {QueryMode::LowerBound, 0, eps}; }
  /// The same request, only interested in distances below `c`.
  QueryRequest with_cutoff(double c) const {
    QueryRequest r = *this;
    r.cutoff = c;
    return r;
  }
};

/// Outcome of one pair query. Points are in world.
struct DistanceResult {
  /// Exact: the distance. LowerBound: L with L <= distance <= L + tolerance. Bounded: if
  /// at_least_threshold, a certified lower bound >= threshold, else the length (< threshold) of a
  /// real connecting segment (an upper bound).
  double distance = std::numeric_limits<double>::infinity();
  /// Bounded: the answer. Exact/LowerBound: distance >= threshold (threshold defaults to 0).
  bool at_least_threshold = true;
  /// The meshes touch or interpenetrate (exact mode: distance == 0).
  bool intersecting = false;
  /// Exact/LowerBound with a finite cutoff: no real pair closer than the cutoff exists, so the
  /// distance is >= cutoff. Then Exact reports distance = cutoff (a certified lower bound) and
  /// LowerBound a certified L >= cutoff - tolerance; points, if any, are a real pair >= cutoff.
  bool beyond_cutoff = false;
  /// p_W on A, q_W on B: a real pair of surface points; |q_W - p_W| is the exact distance in
  /// exact mode, and an upper bound otherwise. Valid iff has_points.
  bool has_points = false;
  Vec3 p_W = Vec3::Zero(), q_W = Vec3::Zero();
  /// Triangles holding p_W and q_W (-1 when the pair came from GJK vertices).
  int triangle_a = -1, triangle_b = -1;
};

/// Work counters of one query (for tests and profiles).
struct QueryStats {
  int gjk_calls = 0;
  int triangle_tests = 0;
  int hash_stages = 0;
  int splits = 0;
};

/// Per-pair memory carried from one query to the next (temporal coherence): the last separating
/// direction warm-starts GJK and the last closest triangles give a tight first upper bound.
/// Owned by the caller, one per (thread, pair); a default-constructed one is empty.
struct PairCoherence {
  Vec3 direction_A = Vec3::Zero();
  int triangle_a = -1, triangle_b = -1;
  /// The triangles' distance as last measured (frame A points), at relative pose X_AB between
  /// meshes mesh_a and mesh_b: a query of the same meshes at exactly that pose (e.g. a
  /// lower-bound refinement after a bounded check) takes it instead of measuring again. Kept
  /// by mesh_distance(); valid iff measured_a is not null.
  const void* measured_a = nullptr;
  const void* measured_b = nullptr;
  Isometry3 measured_X_AB = Isometry3::Identity();
  double measured_distance = 0;
  Vec3 measured_p_A = Vec3::Zero(), measured_q_A = Vec3::Zero();
};

struct MeshDistanceOptions {
  /// Use the meshes' lazily built decomposition trees (kept between queries). Off: split in
  /// scratch for every query, keeping nothing but each mesh's root hull (the paper's
  /// no-precomputation setting, whose stage 1 is GJK on the meshes' hulls).
  bool use_cache = true;
  /// Node pairs with both sides at most this many triangles are resolved triangle by triangle.
  std::uint32_t leaf_triangles = 4;
  /// With the cache, node pairs above this many vertices skip GJK and are bounded by box/sphere
  /// tests and split instead (chosen when support scanned every vertex; with hull climbing a
  /// limit of 512 measured the same, see docs/benchmarks.md).
  std::uint32_t gjk_max_vertices = 256;
  /// With the cache, hull-disjoint node pairs above this many triangles are split rather than
  /// hashed (descending the tree is cheaper than hashing everything).
  std::uint32_t hash_max_triangles = 64;
};

/// Per-thread scratch for mesh_distance(). Grows to the largest meshes seen, then queries
/// allocate nothing. Not thread-safe: one per thread.
class MeshDistanceScratch {
 public:
  MeshDistanceScratch();
  ~MeshDistanceScratch();
  MeshDistanceScratch(MeshDistanceScratch&&) noexcept;
  MeshDistanceScratch& operator=(MeshDistanceScratch&&) noexcept;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Distance between mesh a at X_WA and mesh b at X_WB. Preconditions: both meshes non-empty,
/// request.tolerance >= 0. Thread-safe for distinct scratch/coherence objects (the meshes are
/// shared read-only; their caches are built under once_flags). `coherence` may be null.
DistanceResult mesh_distance(const DistanceMesh& a, const Isometry3& X_WA, const DistanceMesh& b,
                             const Isometry3& X_WB, const QueryRequest& request,
                             MeshDistanceScratch& scratch, PairCoherence* coherence = nullptr,
                             const MeshDistanceOptions& options = {}, QueryStats* stats = nullptr);

/// Reference: minimum over all triangle pairs with triangle_distance(), skipping only pairs whose
/// boxes are already farther apart than the best so far; or, if `cross_check`, every pair with
/// triangle_distance_brute_force(). O(n*m); for tests and the full-size sweep.
DistanceResult mesh_distance_brute_force(const TriangleMesh& a, const Isometry3& X_WA,
                                         const TriangleMesh& b, const Isometry3& X_WB,
                                         bool cross_check = false);

}  // namespace attache::proximity
