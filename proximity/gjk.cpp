#include "proximity/gjk.h"

#include <cmath>

namespace attache::proximity {
namespace {

struct SimplexPoint {
  Vec3 w;  // a - b
  Vec3 a, b;
  std::uint32_t ia, ib;
};

/// Simplex with barycentric weights of its closest point to the origin.
struct Simplex {
  SimplexPoint pts[4];
  double lambda[4];
  int size = 0;
};

/// Reduces `s` to the smallest sub-simplex containing the point closest to the origin and sets
/// the weights. Returns false if the origin lies inside a full tetrahedron (overlap).
bool closest_to_origin(Simplex& s);

void keep(Simplex& s, std::initializer_list<int> which, std::initializer_list<double> weights) {
  SimplexPoint p[4];
  int n = 0;
  for (int i : which) p[n++] = s.pts[i];
  n = 0;
  for (double l : weights) s.lambda[n++] = l;
  for (int i = 0; i < n; ++i) s.pts[i] = p[i];
  s.size = n;
}

void solve_segment(Simplex& s) {
  const Vec3 ab = s.pts[1].w - s.pts[0].w;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? -s.pts[0].w.dot(ab) / len2 : 0.0;
  if (t <= 0) return keep(s, {0}, {1.0});
  if (t >= 1) return keep(s, {1}, {1.0});
  s.lambda[0] = 1 - t;
  s.lambda[1] = t;
}

/// Ericson's Voronoi-region test with the query point at the origin.
void solve_triangle(Simplex& s) {
  const Vec3 a = s.pts[0].w, b = s.pts[1].w, c = s.pts[2].w;
  const Vec3 ab = b - a, ac = c - a, ap = -a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return keep(s, {0}, {1.0});
  const Vec3 bp = -b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return keep(s, {1}, {1.0});
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double t = d1 / (d1 - d3);
    return keep(s, {0, 1}, {1 - t, t});
  }
  const Vec3 cp = -c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return keep(s, {2}, {1.0});
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return keep(s, {0, 2}, {1 - t, t});
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return keep(s, {1, 2}, {1 - t, t});
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {
    // Degenerate (collinear) triangle: the best of its edges.
    Simplex best;
    double best_d2 = std::numeric_limits<double>::infinity();
    const int edges[3][2] = {{0, 1}, {1, 2}, {0, 2}};
    for (const auto& e : edges) {
      Simplex t;
      t.pts[0] = s.pts[e[0]];
      t.pts[1] = s.pts[e[1]];
      t.size = 2;
      solve_segment(t);
      Vec3 v = Vec3::Zero();
      for (int i = 0; i < t.size; ++i) v += t.lambda[i] * t.pts[i].w;
      if (v.squaredNorm() < best_d2) {
        best_d2 = v.squaredNorm();
        best = t;
      }
    }
    s = best;
    return;
  }
  s.lambda[0] = va / sum;
  s.lambda[1] = vb / sum;
  s.lambda[2] = vc / sum;
}

bool solve_tetrahedron(Simplex& s) {
  // The origin is inside unless it lies beyond some face (on the side away from the opposite
  // vertex); the closest point is then on one of those faces.
  static const int faces[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
  Simplex best;
  double best_d2 = std::numeric_limits<double>::infinity();
  bool outside_any = false;
  for (const auto& f : faces) {
    const Vec3& a = s.pts[f[0]].w;
    const Vec3 n = (s.pts[f[1]].w - a).cross(s.pts[f[2]].w - a);
    const double side_origin = n.dot(-a);
    const double side_opposite = n.dot(s.pts[f[3]].w - a);
    // Degenerate (flat) tetrahedron: treat every face as a candidate.
    if (side_opposite != 0 && side_origin * side_opposite >= 0) continue;
    outside_any = true;
    Simplex t;
    t.pts[0] = s.pts[f[0]];
    t.pts[1] = s.pts[f[1]];
    t.pts[2] = s.pts[f[2]];
    t.size = 3;
    solve_triangle(t);
    Vec3 v = Vec3::Zero();
    for (int i = 0; i < t.size; ++i) v += t.lambda[i] * t.pts[i].w;
    if (v.squaredNorm() < best_d2) {
      best_d2 = v.squaredNorm();
      best = t;
    }
  }
  if (!outside_any) return false;
  s = best;
  return true;
}

bool closest_to_origin(Simplex& s) {
  switch (s.size) {
    case 1:
      s.lambda[0] = 1;
      return true;
    case 2:
      solve_segment(s);
      return true;
    case 3:
      solve_triangle(s);
      return true;
    default:
      return solve_tetrahedron(s);
  }
}

}  // namespace

std::uint32_t support_index(const VertexSet& set, const Vec3& d) {
  std::uint32_t best = 0;
  double best_dot = -std::numeric_limits<double>::infinity();
  const double dx = d.x(), dy = d.y(), dz = d.z();
  for (std::uint32_t i = 0; i < set.count; ++i) {
    const Vec3& v = set.vertices[set.indices[i]];
    const double dot = dx * v.x() + dy * v.y() + dz * v.z();
    if (dot > best_dot) {
      best_dot = dot;
      best = i;
    }
  }
  return best;
}

GjkResult gjk_distance(const VertexSet& a, const VertexSet& b, const Isometry3& X_AB,
                       const GjkOptions& options) {
  const Eigen::Matrix3d R_BA = X_AB.linear().transpose();
  GjkResult result;
  // Hull vertices of the previous support: consecutive directions are close, so the next
  // climb starts next to its answer.
  std::uint32_t warm_a = ConvexHull::kColdStart, warm_b = ConvexHull::kColdStart;
  auto vertex = [](const VertexSet& set, const Vec3& d, std::uint32_t& warm) {
    if (set.hull) {
      warm = set.hull->support(d, warm);
      return set.hull->mesh_index(warm);
    }
    return set.indices[support_index(set, d)];
  };
  double best_pair2 = std::numeric_limits<double>::infinity();
  auto support = [&](const Vec3& d_A) {  // support of D = A - B in direction d (frame A)
    SimplexPoint sp;
    sp.ia = vertex(a, d_A, warm_a);
    sp.ib = vertex(b, R_BA * (-d_A), warm_b);
    sp.a = a.vertices[sp.ia];
    sp.b = X_AB * b.vertices[sp.ib];
    sp.w = sp.a - sp.b;
    // The square root only for pairs that can be closer (sqrt is monotone, so the same pairs
    // win as when comparing lengths).
    const double pair2 = sp.w.squaredNorm();
    if (pair2 < best_pair2) {
      const double pair = std::sqrt(pair2);
      if (pair < result.upper_bound) {
        result.upper_bound = pair;
        best_pair2 = pair2;
        result.vertex_a = sp.ia;
        result.vertex_b = sp.ib;
      }
    }
    return sp;
  };

  Vec3 dir = options.initial_direction_A;
  if (!(dir.squaredNorm() > 0)) dir = X_AB * b.vertices[b.indices[0]] - a.vertices[a.indices[0]];
  if (!(dir.squaredNorm() > 0)) dir = Vec3::UnitX();

  Simplex s;
  s.pts[0] = support(dir);
  s.lambda[0] = 1;
  s.size = 1;
  Vec3 v = s.pts[0].w;
  double v2 = v.squaredNorm();
  double lower = 0;
  Vec3 lower_dir = Vec3::Zero();
  const double give_up2 =
      options.give_up_below > 0 ? options.give_up_below * options.give_up_below : -1.0;
  bool overlap = false;

  for (int it = 0; it < options.max_iterations; ++it) {
    result.iterations = it + 1;
    if (result.upper_bound < options.stop_upper_bound) break;
    // |v| bounds the hull distance from above, and the hull distance bounds every gap.
    if (v2 < give_up2) break;
    const double scale_tol = options.absolute_tolerance;
    if (v2 <= scale_tol * scale_tol) {
      overlap = true;
      break;
    }
    const SimplexPoint w = support(-v);
    const double vn = std::sqrt(v2);
    const double gap = v.dot(w.w) / vn;  // support-plane gap along v: certified lower bound
    if (gap > lower) {
      lower = gap;
      lower_dir = -v / vn;
    }
    if (lower >= options.stop_lower_bound) break;
    if (vn - lower <= options.relative_tolerance * vn + options.absolute_tolerance) break;
    bool duplicate = false;
    for (int i = 0; i < s.size; ++i)
      if (s.pts[i].ia == w.ia && s.pts[i].ib == w.ib) duplicate = true;
    if (duplicate) break;
    s.pts[s.size] = w;
    ++s.size;
    if (!closest_to_origin(s)) {
      overlap = true;
      break;
    }
    Vec3 next = Vec3::Zero();
    for (int i = 0; i < s.size; ++i) next += s.lambda[i] * s.pts[i].w;
    const double next2 = next.squaredNorm();
    if (!(next2 < v2)) break;  // no progress: rounding floor reached
    v = next;
    v2 = next2;
  }

  Vec3 p = Vec3::Zero(), q = Vec3::Zero();
  for (int i = 0; i < s.size; ++i) {
    p += s.lambda[i] * s.pts[i].a;
    q += s.lambda[i] * s.pts[i].b;
  }
  result.p_A = p;
  result.q_A = q;
  result.overlap = overlap;
  result.lower_bound = overlap ? 0.0 : lower;
  result.hull_distance = overlap ? 0.0 : std::sqrt(v2);
  result.direction_A = overlap ? Vec3::Zero() : lower_dir;
  return result;
}

}  // namespace attache::proximity
