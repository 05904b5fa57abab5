#pragma once
// Gilbert–Johnson–Keerthi distance between the convex hulls of two vertex sets, without building
// the hulls: support(d) = the vertex maximising d·v. Used by the mesh distance algorithm
// (paper §IV, stage 1) for a certified lower bound and a real-vertex upper bound.

#include <cstdint>
#include <limits>

#include "core/mesh.h"
#include "proximity/convex_hull.h"

namespace attache::proximity {

/// A set of vertices of a mesh: vertices[indices[i]] for i < count. Not owning.
struct VertexSet {
  const Vec3* vertices = nullptr;
  const std::uint32_t* indices = nullptr;
  std::uint32_t count = 0;
  /// Optional: the convex hull of exactly these vertices. With it support mapping climbs the
  /// hull's edge graph (warm-started per GJK call) instead of scanning every vertex.
  const ConvexHull* hull = nullptr;
};

struct GjkOptions {
  /// Stop as soon as the certified lower bound reaches this value (bounded queries, pruning).
  double stop_lower_bound = std::numeric_limits<double>::infinity();
  /// Stop as soon as a real vertex pair closer than this is found.
  double stop_upper_bound = -1;
  /// Stop as soon as the hull distance is proven below this (the closest point of the current
  /// simplex is nearer): for a caller that only asks whether the lower bound reaches
  /// stop_lower_bound, which it then cannot. Negative: never.
  double give_up_below = -1;
  /// Converged when (upper - lower) <= relative_tolerance * upper + absolute_tolerance.
  double relative_tolerance = 1e-9;
  double absolute_tolerance = 1e-12;
  int max_iterations = 64;
  /// Initial search direction in frame A pointing from A towards B (e.g. the last query's
  /// separating direction); zero = use the offset between the first vertices.
  Vec3 initial_direction_A = Vec3::Zero();
};

struct GjkResult {
  /// Certified lower bound on the distance between the hulls (and so between the meshes):
  /// max over iterations of the support-plane gap; 0 when the hulls overlap.
  double lower_bound = 0;
  /// Distance between the witness points (>= lower_bound; equal up to tolerance when converged).
  double hull_distance = 0;
  bool overlap = false;
  /// Witness points on hull(A) and hull(B), frame A.
  Vec3 p_A = Vec3::Zero(), q_A = Vec3::Zero();
  /// Unit direction from A to B for which lower_bound was certified (frame A); zero on overlap.
  Vec3 direction_A = Vec3::Zero();
  /// Distance of the closest real vertex pair seen (an upper bound on the mesh distance), the
  /// vertex indices and positions (frame A).
  double upper_bound = std::numeric_limits<double>::infinity();
  std::uint32_t vertex_a = 0, vertex_b = 0;
  int iterations = 0;
};

/// GJK between hull(a) (frame A) and hull(b) (frame B, placed by X_AB). Preconditions: both sets
/// non-empty. Pure, allocation-free, thread-safe. Terminates within max_iterations; if rounding
/// stalls progress the answer is still a valid (possibly looser) lower bound.
GjkResult gjk_distance(const VertexSet& a, const VertexSet& b, const Isometry3& X_AB,
                       const GjkOptions& options = {});

/// Index (into set.indices) of the vertex maximising d·v (the first one on ties). Linear scan
/// over every vertex; ignores set.hull (the reference the hull's support is tested against).
std::uint32_t support_index(const VertexSet& set, const Vec3& d);

}  // namespace attache::proximity
