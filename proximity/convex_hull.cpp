#include "proximity/convex_hull.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include "proximity/exact_predicates.h"

namespace attache::proximity {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
/// Hulls up to this many vertices are scanned rather than climbed: a scan of a few dozen packed
/// vertices costs about what a climb's neighbour visits do (tests/bench/bench_proximity.cpp,
/// support table).
constexpr std::uint32_t kClimbMinVertices = 24;
/// Independent maxima the scan keeps (see support_scan()).
constexpr std::uint32_t kLanes = 4;
/// tan(22.5 deg): a direction component below this share of the largest rounds to 0 when a cold
/// climb picks its start among the 26 cube directions.
constexpr double kCellTan = 0.41421356237309503;
/// Largest plateau (vertices tied at the maximum) support() searches for the scan's choice.
constexpr int kMaxPlateau = 64;

bool lex_less(const Vec3& a, const Vec3& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

/// Exactly collinear: the cross product's three components (the projected orientations) vanish.
bool collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  return orient2d_sign(a, b, c, 0, 1) == 0 && orient2d_sign(a, b, c, 1, 2) == 0 &&
         orient2d_sign(a, b, c, 2, 0) == 0;
}

inline double dot(const Vec3& d, const Vec3& v) {
  // Written out exactly like support_index() so both rank vertices identically.
  return d.x() * v.x() + d.y() * v.y() + d.z() * v.z();
}

struct Face {
  std::uint32_t v[3];
  std::uint32_t nb[3] = {kNone, kNone, kNone};  ///< face across edge (v[i], v[i+1])
  std::vector<std::uint32_t> outside;           ///< input points strictly outside this face
  std::uint32_t stamp = 0;                      ///< visibility test of the current eye point done
  bool visible = false;
  bool alive = true;
};

struct HorizonEdge {
  std::uint32_t a, b, outer;
};

}  // namespace

ConvexHull::ConvexHull(const Vec3* vertices, const std::uint32_t* indices, std::uint32_t count) {
  assert(count > 0);
  std::vector<Vec3> p(count);
  for (std::uint32_t i = 0; i < count; ++i) p[i] = vertices[indices[i]];
  std::uint32_t lo = 0, hi = 0;
  for (std::uint32_t i = 1; i < count; ++i) {
    if (lex_less(p[i], p[lo])) lo = i;
    if (lex_less(p[hi], p[i])) hi = i;
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edge_list;
  if (p[lo] == p[hi]) {  // lexicographic min == max: one repeated point
    dimension_ = 0;
    finish(p, indices, {lo}, edge_list);
    return;
  }
  // Third point: the farthest from the line (lo, hi) in floating point if that is exactly off
  // the line, else any point that is.
  auto first_exact = [&](auto&& value, auto&& ok) {
    std::uint32_t best = kNone;
    double best_value = -1;
    for (std::uint32_t i = 0; i < count; ++i) {
      const double v = value(i);
      if (v > best_value) {
        best_value = v;
        best = i;
      }
    }
    if (best != kNone && ok(best)) return best;
    for (std::uint32_t i = 0; i < count; ++i)
      if (ok(i)) return i;
    return kNone;
  };
  const Vec3 axis = p[hi] - p[lo];
  const std::uint32_t third =
      first_exact([&](std::uint32_t i) { return axis.cross(p[i] - p[lo]).squaredNorm(); },
                  [&](std::uint32_t i) { return !collinear(p[lo], p[hi], p[i]); });
  if (third == kNone) {  // collinear: the lexicographic extremes are the end points
    dimension_ = 1;
    edge_list.emplace_back(lo, hi);
    finish(p, indices, {lo, hi}, edge_list);
    return;
  }
  const std::uint32_t fourth = first_exact(
      [&](std::uint32_t i) { return std::abs(orient3d_value(p[lo], p[hi], p[third], p[i])); },
      [&](std::uint32_t i) { return orient3d_sign(p[lo], p[hi], p[third], p[i]) != 0; });
  if (fourth == kNone) {
    dimension_ = 2;
    int drop = 0;
    while (orient2d_sign(p[lo], p[hi], p[third], (drop + 1) % 3, (drop + 2) % 3) == 0) ++drop;
    build_polygon(p, indices, drop);
    return;
  }
  dimension_ = 3;
  const std::uint32_t simplex[4] = {lo, hi, third, fourth};
  build_polytope(p, indices, simplex);
}

void ConvexHull::build_polygon(const std::vector<Vec3>& p, const std::uint32_t* indices,
                               int drop_axis) {
  // Coplanar: the projection onto the plane without `drop_axis` is injective and keeps
  // orientations (up to one global sign), so Andrew's monotone chain there is exact.
  const int i = (drop_axis + 1) % 3, j = (drop_axis + 2) % 3;
  std::vector<std::uint32_t> order(p.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  auto key_less = [&](std::uint32_t x, std::uint32_t y) {
    if (p[x][i] != p[y][i]) return p[x][i] < p[y][i];
    if (p[x][j] != p[y][j]) return p[x][j] < p[y][j];
    return x < y;
  };
  std::sort(order.begin(), order.end(), key_less);
  order.erase(std::unique(order.begin(), order.end(),
                          [&](std::uint32_t x, std::uint32_t y) {
                            return p[x][i] == p[y][i] && p[x][j] == p[y][j];
                          }),
              order.end());
  std::vector<std::uint32_t> chain;
  auto sweep = [&](auto begin, auto end) {
    const std::size_t base = chain.size();
    for (auto it = begin; it != end; ++it) {
      while (chain.size() >= base + 2 &&
             orient2d_sign(p[chain[chain.size() - 2]], p[chain.back()], p[*it], i, j) <= 0)
        chain.pop_back();
      chain.push_back(*it);
    }
    chain.pop_back();  // the last point starts the other half
  };
  sweep(order.begin(), order.end());
  sweep(order.rbegin(), order.rend());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edge_list;
  for (std::uint32_t k = 0; k < chain.size(); ++k)
    edge_list.emplace_back(chain[k], chain[(k + 1) % chain.size()]);
  finish(p, indices, chain, edge_list);
}

void ConvexHull::build_polytope(const std::vector<Vec3>& p, const std::uint32_t* indices,
                                const std::uint32_t (&s)[4]) {
  std::vector<Face> faces;
  auto orient = [&](const Face& f, std::uint32_t q) {
    return orient3d_sign(p[f.v[0]], p[f.v[1]], p[f.v[2]], p[q]);
  };
  const int tri[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
  for (const auto& t : tri) {
    Face f;
    f.v[0] = s[t[0]];
    f.v[1] = s[t[1]];
    f.v[2] = s[t[2]];
    if (orient(f, s[t[3]]) > 0) std::swap(f.v[1], f.v[2]);  // outward normals
    faces.push_back(std::move(f));
  }
  for (Face& f : faces)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = f.v[e], b = f.v[(e + 1) % 3];
      for (std::uint32_t g = 0; g < faces.size(); ++g)
        for (int k = 0; k < 3; ++k)
          if (faces[g].v[k] == b && faces[g].v[(k + 1) % 3] == a) f.nb[e] = g;
    }
  for (std::uint32_t q = 0; q < p.size(); ++q) {
    if (q == s[0] || q == s[1] || q == s[2] || q == s[3]) continue;
    for (Face& f : faces)
      if (orient(f, q) > 0) {
        f.outside.push_back(q);
        break;
      }
  }

  std::vector<std::uint32_t> start_face(p.size(), kNone), end_face(p.size(), kNone);
  std::vector<std::uint32_t> visible, stack, created;
  std::vector<HorizonEdge> horizon;
  std::uint32_t stamp = 0;
  for (std::uint32_t fi = 0; fi < faces.size(); ++fi) {
    while (faces[fi].alive && !faces[fi].outside.empty()) {
      // The farthest outside point (floating point suffices for the choice).
      const Face& f0 = faces[fi];
      std::uint32_t eye = f0.outside.front();
      double far = -1;
      for (std::uint32_t q : f0.outside) {
        const double d = orient3d_value(p[f0.v[0]], p[f0.v[1]], p[f0.v[2]], p[q]);
        if (d > far) {
          far = d;
          eye = q;
        }
      }
      // Faces that see the eye (connected on a convex polytope) and the horizon around them,
      // each horizon edge oriented as in its visible face.
      ++stamp;
      visible.assign(1, fi);
      stack.assign(1, fi);
      faces[fi].stamp = stamp;
      faces[fi].visible = true;
      horizon.clear();
      while (!stack.empty()) {
        const std::uint32_t f = stack.back();
        stack.pop_back();
        for (int e = 0; e < 3; ++e) {
          const std::uint32_t g = faces[f].nb[e];
          if (faces[g].stamp != stamp) {
            faces[g].stamp = stamp;
            faces[g].visible = orient(faces[g], eye) > 0;
            if (faces[g].visible) {
              visible.push_back(g);
              stack.push_back(g);
            }
          }
          if (!faces[g].visible) horizon.push_back({faces[f].v[e], faces[f].v[(e + 1) % 3], g});
        }
      }
      // A cone of new faces from the horizon to the eye.
      created.clear();
      for (const HorizonEdge& h : horizon) {
        const std::uint32_t nf = static_cast<std::uint32_t>(faces.size());
        Face f;
        f.v[0] = h.a;
        f.v[1] = h.b;
        f.v[2] = eye;
        f.nb[0] = h.outer;
        Face& outer = faces[h.outer];
        for (int k = 0; k < 3; ++k)
          if (outer.v[k] == h.b && outer.v[(k + 1) % 3] == h.a) outer.nb[k] = nf;
        assert(start_face[h.a] == kNone && end_face[h.b] == kNone);  // a simple cycle
        start_face[h.a] = nf;
        end_face[h.b] = nf;
        faces.push_back(std::move(f));
        created.push_back(nf);
      }
      for (std::uint32_t nf : created) {
        Face& f = faces[nf];
        f.nb[1] = start_face[f.v[1]];
        f.nb[2] = end_face[f.v[0]];
        assert(f.nb[1] != kNone && f.nb[2] != kNone);
      }
      for (std::uint32_t nf : created)
        start_face[faces[nf].v[0]] = end_face[faces[nf].v[1]] = kNone;
      // Points outside the removed faces move to a new face they are outside of, or are inside.
      for (std::uint32_t vf : visible) {
        faces[vf].alive = false;
        std::vector<std::uint32_t> points;
        points.swap(faces[vf].outside);
        for (std::uint32_t q : points) {
          if (q == eye) continue;
          for (std::uint32_t nf : created)
            if (orient(faces[nf], q) > 0) {
              faces[nf].outside.push_back(q);
              break;
            }
        }
      }
    }
  }

  // The surface's vertices, edges and one incident face each.
  std::vector<std::vector<std::uint32_t>> nbrs(p.size());
  std::vector<std::uint32_t> face_of(p.size(), kNone);
  for (std::uint32_t fi = 0; fi < faces.size(); ++fi) {
    const Face& f = faces[fi];
    if (!f.alive) continue;
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = f.v[e], b = f.v[(e + 1) % 3];
      face_of[a] = fi;
      nbrs[a].push_back(b);  // each directed edge once: b's list gets a from the other face
    }
  }
  // A point that lies inside a facet of the hull (every neighbour in the plane of its faces:
  // the centre of a cylinder's cap, a point a tie made the eye) is not a vertex of the
  // polytope, and a climb can stall there: for d against that facet's normal all its
  // neighbours tie with it although the maximum is elsewhere. Such points leave the graph; their
  // neighbours are joined pairwise, a superset of a triangulation of the hole (extra edges
  // never stop a climb early). Points inside an edge are harmless (the two facets' wedge is
  // still spanned by the edges) and stay.
  std::vector<bool> removed(p.size(), false);
  for (std::uint32_t v = 0; v < p.size(); ++v) {
    if (face_of[v] == kNone) continue;
    const Face& f = faces[face_of[v]];
    bool inside_facet = true;
    for (std::uint32_t u : nbrs[v])
      if (orient(f, u) != 0) {
        inside_facet = false;
        break;
      }
    if (!inside_facet) continue;
    removed[v] = true;
    std::vector<std::uint32_t> link;
    for (std::uint32_t u : nbrs[v])
      if (!removed[u]) link.push_back(u);
    for (std::uint32_t u : link) {
      auto& l = nbrs[u];
      l.erase(std::remove(l.begin(), l.end(), v), l.end());
      for (std::uint32_t w : link)
        if (w != u) l.push_back(w);
    }
    nbrs[v].clear();
  }
  std::vector<std::uint32_t> used;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edge_list;
  for (std::uint32_t v = 0; v < p.size(); ++v) {
    if (face_of[v] == kNone || removed[v]) continue;
    used.push_back(v);
    for (std::uint32_t u : nbrs[v])
      if (!removed[u]) edge_list.emplace_back(std::min(u, v), std::max(u, v));
  }
  std::sort(edge_list.begin(), edge_list.end());
  edge_list.erase(std::unique(edge_list.begin(), edge_list.end()), edge_list.end());
  finish(p, indices, used, edge_list);
}

void ConvexHull::finish(const std::vector<Vec3>& p, const std::uint32_t* indices,
                        std::vector<std::uint32_t> used,
                        const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edge_list) {
  // Hull vertices in input order, so that a scan over them keeps the same first maximum as a
  // scan over the input, and ties resolve alike (see support()).
  std::sort(used.begin(), used.end());
  std::vector<std::uint32_t> position(p.size(), kNone);
  points_.clear();
  mesh_index_.clear();
  xs_.clear();
  ys_.clear();
  zs_.clear();
  for (std::uint32_t u : used) {
    position[u] = static_cast<std::uint32_t>(points_.size());
    points_.push_back(p[u]);
    mesh_index_.push_back(indices[u]);
    xs_.push_back(p[u].x());
    ys_.push_back(p[u].y());
    zs_.push_back(p[u].z());
  }
  for (int k = 0; k < 27; ++k) {
    const Vec3 d(k / 9 - 1, (k / 3) % 3 - 1, k % 3 - 1);
    start_[k] = d.squaredNorm() > 0 ? support_scan(d) : 0;
  }
  offsets_.assign(used.size() + 1, 0);
  for (const auto& [a, b] : edge_list) {
    ++offsets_[position[a] + 1];
    ++offsets_[position[b] + 1];
  }
  for (std::size_t h = 0; h < used.size(); ++h) offsets_[h + 1] += offsets_[h];
  adjacency_.assign(offsets_.back(), 0);
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (const auto& [a, b] : edge_list) {
    adjacency_[fill[position[a]]++] = position[b];
    adjacency_[fill[position[b]]++] = position[a];
  }
  neighbours_.clear();
  for (std::uint32_t h : adjacency_) neighbours_.push_back({xs_[h], ys_[h], zs_[h], h});
}

std::uint32_t ConvexHull::support_scan(const Vec3& d) const {
  // Four independent branch-free lanes over packed coordinates: the running maximum of one lane
  // does not wait for the others, and the compare does not mispredict on changing directions.
  // Each lane keeps its first maximum; merging prefers the lower index on ties, so the result
  // is the first maximum overall, as in support_index().
  const double dx = d.x(), dy = d.y(), dz = d.z();
  const double* x = xs_.data();
  const double* y = ys_.data();
  const double* z = zs_.data();
  const std::uint32_t n = size();
  constexpr double kNegInf = -std::numeric_limits<double>::infinity();
  double best[kLanes] = {kNegInf, kNegInf, kNegInf, kNegInf};
  std::uint32_t at[kLanes] = {0, 0, 0, 0};
  std::uint32_t i = 0;
  for (; i + kLanes <= n; i += kLanes)
    for (std::uint32_t k = 0; k < kLanes; ++k) {
      const double v = dx * x[i + k] + dy * y[i + k] + dz * z[i + k];
      const bool better = v > best[k];
      best[k] = better ? v : best[k];
      at[k] = better ? i + k : at[k];
    }
  for (std::uint32_t k = 0; i < n; ++i, ++k) {
    const double v = dx * x[i] + dy * y[i] + dz * z[i];
    if (v > best[k]) {
      best[k] = v;
      at[k] = i;
    }
  }
  std::uint32_t result = at[0];
  double value = best[0];
  for (std::uint32_t k = 1; k < kLanes; ++k)
    if (best[k] > value || (best[k] == value && at[k] < result)) {
      value = best[k];
      result = at[k];
    }
  return result;
}

std::uint32_t ConvexHull::support(const Vec3& d, std::uint32_t start) const {
  if (points_.size() <= kClimbMinVertices) return support_scan(d);
  if (start >= points_.size()) {
    // Cold: the support of the nearest of the 26 cube directions (each component of d rounded
    // to -1, 0 or 1 relative to the largest, at tan 22.5 deg) is already near the answer.
    const double m = kCellTan * std::max({std::abs(d.x()), std::abs(d.y()), std::abs(d.z())});
    auto sign = [m](double c) { return c > m ? 2 : (c < -m ? 0 : 1); };
    start = start_[9 * sign(d.x()) + 3 * sign(d.y()) + sign(d.z())];
  }
  // Steepest ascent: strictly increasing values, so it ends, at a vertex no neighbour beats.
  std::uint32_t at = start;
  double value = dot(d, points_[at]);
  const double dx = d.x(), dy = d.y(), dz = d.z();
  constexpr double kNegInf = -std::numeric_limits<double>::infinity();
  for (;;) {
    // The best neighbour, branch-free (which neighbour wins is unpredictable).
    double best = kNegInf;
    std::uint32_t arg = at;
    const Neighbour* end = neighbours_.data() + offsets_[at + 1];
    for (const Neighbour* n = neighbours_.data() + offsets_[at]; n != end; ++n) {
      const double v = dx * n->x + dy * n->y + dz * n->z;
      const bool better = v > best;
      best = better ? v : best;
      arg = better ? n->h : arg;
    }
    if (best > value) {
      value = best;
      at = arg;
      continue;
    }
    if (best < value) return at;
    break;  // a neighbour ties with the maximum
  }
  // On a plateau (d normal to a hull face or edge, common once GJK has converged onto a face)
  // take its lowest-numbered vertex, the one a scan would keep, so that GJK visits the same
  // vertices either way. Plateaus are faces: small; a larger one is cut off, still a tie.
  std::uint32_t plateau[kMaxPlateau];
  int size = 0;
  plateau[size++] = at;
  std::uint32_t best = at;
  for (int i = 0; i < size; ++i)
    for (const std::uint32_t* n = neighbours_begin(plateau[i]); n != neighbours_end(plateau[i]);
         ++n) {
      if (size == kMaxPlateau) return best;
      if (dot(d, points_[*n]) != value || std::find(plateau, plateau + size, *n) != plateau + size)
        continue;
      plateau[size++] = *n;
      best = std::min(best, *n);
    }
  return best;
}

}  // namespace attache::proximity
