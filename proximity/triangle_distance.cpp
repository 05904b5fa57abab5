#include "proximity/triangle_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace attache::proximity {
namespace {

/// sin^2 of the angle below which two edges count as nearly parallel: the unconstrained solution
/// is then ill-conditioned and the endpoint candidates are evaluated as well.
constexpr double kNearlyParallelSin2 = 1e-10;
/// Relative slack of the separating-slab certificate (scaled by feature sizes): rounding in the
/// dot products must not reject a true certificate. The distance error it admits is at most
/// 2 * kCertificateSlack * triangle size.
constexpr double kCertificateSlack = 1e-12;
/// |n|^2 <= kDegenerateArea2 * |ab|^2 |ac|^2 marks a triangle as degenerate (collinear corners).
constexpr double kDegenerateArea2 = 1e-24;
/// Below this sin^2 of the corner angle a triangle counts as a sliver: the Voronoi-region tests
/// (products of cancelling dot products) can pick the wrong region, so the projection-based
/// routine is used instead.
constexpr double kSliverSin2 = 1e-4;

double clamp01(double x) {
  return x < 0 ? 0 : (x > 1 ? 1 : x);
}

ClosestPair make_pair(const Vec3& p, const Vec3& q) {
  return {(q - p).squaredNorm(), p, q};
}

void keep_min(ClosestPair& best, const ClosestPair& c) {
  if (c.distance_squared < best.distance_squared) best = c;
}

/// |ab x ac|^2 / (longest edge)^4: ~sin^2 of the smallest angle; 0 for collinear corners.
double shape_quality(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a;
  const double e2 = std::max({ab.squaredNorm(), ac.squaredNorm(), (c - b).squaredNorm()});
  if (!(e2 > 0)) return 0;
  return ab.cross(ac).squaredNorm() / (e2 * e2);
}

bool degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  return shape_quality(a, b, c) <= kDegenerateArea2;
}

/// Closest point on a degenerate triangle: the best of its three edges.
Vec3 closest_on_edges(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 c0 = closest_point_on_segment(x, a, b);
  const Vec3 c1 = closest_point_on_segment(x, b, c);
  const Vec3 c2 = closest_point_on_segment(x, c, a);
  const double d0 = (c0 - x).squaredNorm(), d1 = (c1 - x).squaredNorm(),
               d2 = (c2 - x).squaredNorm();
  if (d0 <= d1 && d0 <= d2) return c0;
  return d1 <= d2 ? c1 : c2;
}

/// True iff the slab orthogonal to v = q - p through p and q separates the triangles: then |v|
/// is their distance (up to the certificate slack).
bool separates(const TriangleCorners& a, const TriangleCorners& b, const Vec3& p, const Vec3& q) {
  const Vec3 v = q - p;
  // The slack term is >= 0, so a corner on the right side of its plane (the usual case) passes
  // without it: the square roots are taken only for corners slightly beyond the plane. The
  // answer is the same as with the slack always evaluated.
  double vn = -1;
  for (int k = 0; k < 3; ++k) {
    const Vec3 da = a.v[k] - p;
    const double s = v.dot(da);
    if (!(s > 0)) continue;
    if (vn < 0) vn = v.norm();
    if (s > kCertificateSlack * vn * da.norm()) return false;
  }
  for (int k = 0; k < 3; ++k) {
    const Vec3 db = b.v[k] - q;
    const double s = v.dot(db);
    if (!(s < 0)) continue;
    if (vn < 0) vn = v.norm();
    if (s < -kCertificateSlack * vn * db.norm()) return false;
  }
  return true;
}

/// Point where an edge of `e` crosses triangle `t`, if any (non-coplanar crossings only; coplanar
/// overlap shows as a zero feature distance instead).
bool edge_pierces(const Vec3& e0, const Vec3& e1, const TriangleCorners& t, Vec3& hit) {
  const Vec3 n = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]);
  const double s0 = n.dot(e0 - t.v[0]);
  const double s1 = n.dot(e1 - t.v[0]);
  if ((s0 > 0 && s1 > 0) || (s0 < 0 && s1 < 0) || s0 == s1) return false;
  hit = e0 + (s0 / (s0 - s1)) * (e1 - e0);
  for (int k = 0; k < 3; ++k) {
    const Vec3& u = t.v[k];
    const Vec3& w = t.v[(k + 1) % 3];
    if ((w - u).cross(hit - u).dot(n) < 0) return false;
  }
  return true;
}

bool any_edge_pierces(const TriangleCorners& a, const TriangleCorners& b, Vec3& hit) {
  for (int i = 0; i < 3; ++i)
    if (edge_pierces(a.v[i], a.v[(i + 1) % 3], b, hit)) return true;
  for (int i = 0; i < 3; ++i)
    if (edge_pierces(b.v[i], b.v[(i + 1) % 3], a, hit)) return true;
  return false;
}

/// Reference point–triangle: project onto the plane, keep the projection if it is inside
/// (edge-normal signs), else the best edge. Independent of the Voronoi-region routine.
Vec3 closest_point_on_triangle_reference(const Vec3& x, const Vec3& a, const Vec3& b,
                                         const Vec3& c) {
  if (degenerate(a, b, c)) return closest_on_edges(x, a, b, c);
  const Vec3 n = (b - a).cross(c - a);
  const Vec3 proj = x - (n.dot(x - a) / n.squaredNorm()) * n;
  if ((b - a).cross(proj - a).dot(n) >= 0 && (c - b).cross(proj - b).dot(n) >= 0 &&
      (a - c).cross(proj - c).dot(n) >= 0)
    return proj;
  return closest_on_edges(x, a, b, c);
}

/// Reference segment–segment: the four endpoint–segment candidates plus the interior solution of
/// the two lines when it lies inside both segments.
ClosestPair segment_segment_reference(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                      const Vec3& q1) {
  ClosestPair best = make_pair(p0, closest_point_on_segment(p0, q0, q1));
  keep_min(best, make_pair(p1, closest_point_on_segment(p1, q0, q1)));
  keep_min(best, make_pair(closest_point_on_segment(q0, p0, p1), q0));
  keep_min(best, make_pair(closest_point_on_segment(q1, p0, p1), q1));
  const Vec3 d1 = p1 - p0, d2 = q1 - q0;
  const Vec3 n = d1.cross(d2);
  const double n2 = n.squaredNorm();
  if (n2 > 0) {
    const Vec3 r = q0 - p0;
    const double s = r.cross(d2).dot(n) / n2;
    const double t = r.cross(d1).dot(n) / n2;
    if (s >= 0 && s <= 1 && t >= 0 && t <= 1) keep_min(best, make_pair(p0 + s * d1, q0 + t * d2));
  }
  return best;
}

}  // namespace

Vec3 closest_point_on_segment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0) return a;
  return a + clamp01((x - a).dot(ab) / len2) * ab;
}

ClosestPair segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (a <= 0 && e <= 0) return make_pair(p0, q0);
  if (a <= 0) return make_pair(p0, q0 + clamp01(f / e) * d2);
  const double c = d1.dot(r);
  if (e <= 0) return make_pair(p0 + clamp01(-c / a) * d1, q0);
  const double b = d1.dot(d2);
  const Vec3 n = d1.cross(d2);
  const double denom = n.squaredNorm();  // = a*e - b*b without the cancellation
  // Unconstrained minimiser of the two lines, then Ericson's clamp-and-reproject, which is
  // exact for a strictly convex quadratic on the unit square.
  double s = denom > 0 ? clamp01((q0 - p0).cross(d2).dot(n) / denom) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = clamp01(-c / a);
  } else if (t > 1) {
    t = 1;
    s = clamp01((b - c) / a);
  }
  ClosestPair best = make_pair(p0 + s * d1, q0 + t * d2);
  if (denom <= kNearlyParallelSin2 * a * e) {
    // Nearly parallel: the line solution is ill-conditioned, so the optimum (often a whole
    // interval of equal distance) is also sought among the endpoints.
    keep_min(best, make_pair(p0, closest_point_on_segment(p0, q0, q1)));
    keep_min(best, make_pair(p1, closest_point_on_segment(p1, q0, q1)));
    keep_min(best, make_pair(closest_point_on_segment(q0, p0, p1), q0));
    keep_min(best, make_pair(closest_point_on_segment(q1, p0, p1), q1));
  }
  return best;
}

Vec3 closest_point_on_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Voronoi-region walk (Ericson, Real-Time Collision Detection, 5.1.5) for well-shaped
  // triangles; slivers take the projection route.
  if (shape_quality(a, b, c) <= kSliverSin2) return closest_point_on_triangle_reference(x, a, b, c);
  const Vec3 ab = b - a, ac = c - a, ap = x - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = x - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = x - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  if (!(sum > 0) || degenerate(a, b, c)) return closest_on_edges(x, a, b, c);
  const double v = vb / sum, w = vc / sum;
  return a + v * ab + w * ac;
}

TriangleDistance triangle_distance(const TriangleCorners& a, const TriangleCorners& b) {
  ClosestPair best;
  best.distance_squared = std::numeric_limits<double>::infinity();
  auto finish = [](const ClosestPair& c) {
    TriangleDistance out;
    out.distance = std::sqrt(c.distance_squared);
    out.p = c.p;
    out.q = c.q;
    out.intersecting = c.distance_squared == 0;
    return out;
  };
  // Edge pairs first: for separated triangles in general position the closest features are an
  // edge pair about as often as a vertex–face pair, and edge pairs are cheaper.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const ClosestPair c = segment_segment(a.v[i], a.v[(i + 1) % 3], b.v[j], b.v[(j + 1) % 3]);
      if (c.distance_squared == 0) return finish(c);
      if (separates(a, b, c.p, c.q)) return finish(c);
      keep_min(best, c);
    }
  }
  for (int k = 0; k < 3; ++k) {
    const ClosestPair ca =
        make_pair(a.v[k], closest_point_on_triangle(a.v[k], b.v[0], b.v[1], b.v[2]));
    if (ca.distance_squared == 0) return finish(ca);
    if (separates(a, b, ca.p, ca.q)) return finish(ca);
    keep_min(best, ca);
    const ClosestPair cb =
        make_pair(closest_point_on_triangle(b.v[k], a.v[0], a.v[1], a.v[2]), b.v[k]);
    if (cb.distance_squared == 0) return finish(cb);
    if (separates(a, b, cb.p, cb.q)) return finish(cb);
    keep_min(best, cb);
  }
  // No certificate: the triangles intersect, or rounding defeated every certificate (then the
  // minimum over all candidates is still the distance).
  Vec3 hit;
  if (any_edge_pierces(a, b, hit)) return finish({0.0, hit, hit});
  return finish(best);
}

TriangleDistance triangle_distance_brute_force(const TriangleCorners& a, const TriangleCorners& b) {
  TriangleDistance out;
  Vec3 hit;
  if (any_edge_pierces(a, b, hit)) {
    out.p = out.q = hit;
    out.intersecting = true;
    return out;
  }
  ClosestPair best;
  best.distance_squared = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    keep_min(best, make_pair(a.v[k],
                             closest_point_on_triangle_reference(a.v[k], b.v[0], b.v[1], b.v[2])));
    keep_min(best, make_pair(closest_point_on_triangle_reference(b.v[k], a.v[0], a.v[1], a.v[2]),
                             b.v[k]));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      keep_min(best, segment_segment_reference(a.v[i], a.v[(i + 1) % 3], b.v[j], b.v[(j + 1) % 3]));
  out.distance = std::sqrt(best.distance_squared);
  out.p = best.p;
  out.q = best.q;
  out.intersecting = best.distance_squared == 0;
  return out;
}

bool triangles_intersect(const TriangleCorners& a, const TriangleCorners& b) {
  return triangle_distance(a, b).intersecting;
}

}  // namespace attache::proximity
