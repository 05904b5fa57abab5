#pragma once
// Exact distance between primitive features: point–segment, segment–segment, point–triangle and
// triangle–triangle, with closest points. Every routine returns a *real* pair of points (one on
// each feature), so every answer is an upper bound; the triangle routine additionally certifies
// its answer with a separating slab, so it is exact up to rounding (see docs/proximity.md).
//
// All functions are pure and thread-safe; they never allocate.

#include "core/mesh.h"

namespace attache::proximity {

/// Closest pair between two features: `p` on the first, `q` on the second.
struct ClosestPair {
  double distance_squared = 0;
  Vec3 p = Vec3::Zero();
  Vec3 q = Vec3::Zero();
};

/// Closest point to `x` on segment [a, b] (a == b allowed).
Vec3 closest_point_on_segment(const Vec3& x, const Vec3& a, const Vec3& b);

/// Closest points between segments [p0, p1] and [q0, q1]. Robust for (nearly) parallel and
/// degenerate (zero-length) segments: the denominator is |d1 x d2|^2, computed from the cross
/// product rather than the cancelling a*e - b*b, and when it is negligible the endpoint
/// candidates are evaluated too, so the answer never jumps to a wrong endpoint (the failure of
/// PQP's SegPoints, GammaUNC/PQP issue 4).
ClosestPair segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

/// Closest point to `x` on triangle (a, b, c); degenerate (sliver, collinear, point) triangles
/// are handled by falling back to the edges.
Vec3 closest_point_on_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c);

/// Triangle given by its three corners.
struct TriangleCorners {
  Vec3 v[3];
};

/// Result of a triangle–triangle query. `p` on the first triangle, `q` on the second.
struct TriangleDistance {
  double distance = 0;
  Vec3 p = Vec3::Zero();
  Vec3 q = Vec3::Zero();
  /// True iff the triangles intersect (then distance == 0 and p == q is a common point).
  bool intersecting = false;
};

/// Exact distance between two triangles (fast path). Candidates are tried in the order most
/// likely to be closest (edge pairs, then vertex–face); the first candidate whose connecting
/// vector separates the triangles is returned at once (it is provably the minimum). Otherwise
/// the intersection test and the minimum over all candidates decide, so the answer stays right
/// even when rounding defeats every certificate.
TriangleDistance triangle_distance(const TriangleCorners& a, const TriangleCorners& b);

/// Reference routine for tests: the minimum over the 6 point–triangle and the 9 segment–segment
/// distances, and 0 when an edge of one triangle pierces the other. Independent code path
/// (its own segment–segment routine); slower than triangle_distance().
TriangleDistance triangle_distance_brute_force(const TriangleCorners& a, const TriangleCorners& b);

/// True iff the two triangles share at least one point (edges crossing faces, coplanar overlap).
bool triangles_intersect(const TriangleCorners& a, const TriangleCorners& b);

}  // namespace attache::proximity
