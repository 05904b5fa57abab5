#include "proximity/mesh_distance.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "proximity/gjk.h"
#include "proximity/spatial_hash.h"
#include "proximity/triangle_distance.h"

namespace attache::proximity {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Survivor pairs up to this count are swept in slab order instead of hashed: building the
/// table costs more than it saves on small sets.
constexpr std::size_t kSweepMaxPairs = 1024;
/// Lateral inflation slack so that touching rectangles still share a cell despite rounding.
constexpr double kInflateRelative = 1e-9;
constexpr double kInflateAbsolute = 1e-12;
/// Scratch arena bound per side: the live chain of on-the-fly splits holds at most
/// 2n triangle indices and 6n vertex indices for an n-triangle mesh (median splits).
constexpr std::size_t kArenaPerTriangle = 8;
/// Share of a lower-bound query's tolerance granted to GJK's convergence test.
constexpr double kGjkToleranceShare = 0.5;

/// A view of part of a mesh: a cached tree node or a split made in scratch.
struct SubMesh {
  const std::uint32_t* tris = nullptr;
  std::uint32_t ntris = 0;
  const std::uint32_t* verts = nullptr;
  std::uint32_t nverts = 0;
  Aabb box;
  Vec3 center = Vec3::Zero();
  double radius = 0;
  const DecompositionNode* node = nullptr;
  /// Whose hull GJK may use: `node`, or the root's even when splitting in scratch.
  const DecompositionNode* hull_node = nullptr;
};

SubMesh view(const DecompositionNode& n) {
  SubMesh s;
  s.tris = n.triangles.data();
  s.ntris = static_cast<std::uint32_t>(n.triangles.size());
  s.verts = n.vertices.data();
  s.nverts = static_cast<std::uint32_t>(n.vertices.size());
  s.box = n.box;
  s.center = n.center;
  s.radius = n.radius;
  s.node = &n;
  s.hull_node = &n;
  return s;
}

/// A triangle and how far it stays behind its hull's support plane (hash stage, before culling).
struct SlabEntry {
  std::uint32_t tri;
  double slab;
};

struct Survivor {
  std::uint32_t tri;
  double slab;  // how far the triangle stays behind its hull's support plane
  Aabb box;     // frame A
  Rect rect;    // projection onto the plane orthogonal to the separating direction
};

TriangleCorners corners(const TriangleMesh& m, std::uint32_t t) {
  const Triangle& tri = m.triangles()[t];
  return {{m.vertices()[tri[0]], m.vertices()[tri[1]], m.vertices()[tri[2]]}};
}

}  // namespace

struct MeshDistanceScratch::Impl {
  std::vector<std::uint32_t> arena[2];
  std::size_t top[2] = {0, 0};
  std::vector<std::uint32_t> stamp[2];
  std::uint32_t stamp_counter[2] = {0, 0};
  std::vector<Vec3> xb;  // B's vertices in frame A, valid for the vertices of the current node
  std::vector<SlabEntry> ca, cb;
  std::vector<Survivor> sa, sb;
  std::vector<std::uint32_t> candidate_stamp;
  SpatialHash2D hash;
};

MeshDistanceScratch::MeshDistanceScratch() : impl_(std::make_unique<Impl>()) {}
MeshDistanceScratch::~MeshDistanceScratch() = default;
MeshDistanceScratch::MeshDistanceScratch(MeshDistanceScratch&&) noexcept = default;
MeshDistanceScratch& MeshDistanceScratch::operator=(MeshDistanceScratch&&) noexcept = default;

namespace {

class Search {
 public:
  Search(const DistanceMesh& a, const DistanceMesh& b, const Isometry3& X_AB,
         const QueryRequest& request, const MeshDistanceOptions& options,
         MeshDistanceScratch::Impl& s, QueryStats& stats)
      : dA_(a),
        dB_(b),
        A_(a.mesh()),
        B_(b.mesh()),
        X_AB_(X_AB),
        X_BA_(X_AB.inverse()),
        abs_R_(X_AB.linear().cwiseAbs()),
        request_(request),
        options_(options),
        s_(s),
        stats_(stats) {
    eps_ = request.mode == QueryMode::LowerBound ? request.tolerance : 0.0;
    cutoff_ = request.mode == QueryMode::Bounded ? kInf : request.cutoff;
    if (!options.use_cache) {
      prepare_side(0, A_);
      prepare_side(1, B_);
    }
    if (s_.xb.size() < B_.num_vertices()) s_.xb.resize(B_.num_vertices());
  }

  void seed(const PairCoherence& c) {
    if (c.triangle_a < 0 || c.triangle_b < 0) return;
    if (static_cast<std::size_t>(c.triangle_a) >= A_.num_triangles() ||
        static_cast<std::size_t>(c.triangle_b) >= B_.num_triangles())
      return;
    if (c.measured_a == &dA_ && c.measured_b == &dB_ &&
        c.measured_X_AB.matrix() == X_AB_.matrix()) {
      // The same pair at the same pose: the distance below would come out bit for bit the same.
      TriangleDistance d;
      d.distance = c.measured_distance;
      d.p = c.measured_p_A;
      d.q = c.measured_q_A;
      d.intersecting = d.distance == 0;
      record(c.triangle_a, c.triangle_b, d);
      return;
    }
    TriangleCorners tb = corners(B_, c.triangle_b);
    for (Vec3& v : tb.v) v = X_AB_ * v;
    offer(c.triangle_a, c.triangle_b, triangle_distance(corners(A_, c.triangle_a), tb));
  }

  /// Remembers the best pair (if any) in `c` for the next query of this pair.
  void keep(PairCoherence& c) const {
    if (root_dir_.squaredNorm() > 0) c.direction_A = root_dir_;
    if (best_ta_ < 0) return;
    c.triangle_a = best_ta_;
    c.triangle_b = best_tb_;
    c.measured_a = &dA_;
    c.measured_b = &dB_;
    c.measured_X_AB = X_AB_;
    c.measured_distance = best_;
    c.measured_p_A = best_p_;
    c.measured_q_A = best_q_;
  }

  void run(const DistanceMesh& a, const DistanceMesh& b, const PairCoherence* coherence) {
    SubMesh ra = view(a.root()), rb = view(b.root());
    // Without the cache, split in scratch and keep nothing but the roots' hulls (GJK on the
    // whole meshes' hulls, as the paper's stage 1).
    if (!options_.use_cache) ra.node = rb.node = nullptr;
    const double lb = cheap_bound(ra, rb);
    if (coherence) {
      initial_dir_ = coherence->direction_A;
      // A bounded query that the roots' boxes already answer needs no seed pair: a real pair is
      // no closer than a lower bound, so the answer is the same without it (its distance, the
      // root bound, may differ from min(seed, bound) by rounding, ~1e-17 m measured).
      if (!(request_.mode == QueryMode::Bounded && lb >= request_.threshold)) seed(*coherence);
    }
    visit(ra, rb, lb, true);
  }

  DistanceResult result(const Isometry3& X_WA) const {
    DistanceResult r;
    auto take_best = [&] {
      if (best_ < kInf) {
        r.has_points = true;
        r.p_W = X_WA * best_p_;
        r.q_W = X_WA * best_q_;
        r.triangle_a = best_ta_;
        r.triangle_b = best_tb_;
      }
    };
    switch (request_.mode) {
      case QueryMode::Exact:
        r.beyond_cutoff = !(best_ < cutoff_);
        // Beyond the cutoff every part was pruned against it: the cutoff is a lower bound.
        r.distance = r.beyond_cutoff ? cutoff_ : best_;
        take_best();
        r.at_least_threshold = r.distance >= request_.threshold;
        break;
      case QueryMode::LowerBound:
        r.beyond_cutoff = !(best_ < cutoff_);
        r.distance = std::max(0.0, std::min(best_, pruned_));
        take_best();
        r.at_least_threshold = r.distance >= request_.threshold;
        break;
      case QueryMode::Bounded:
        if (done_) {
          r.at_least_threshold = false;
          r.distance = best_;
          take_best();
        } else {
          r.at_least_threshold = true;
          r.distance = std::min(best_, pruned_);
          take_best();
        }
        break;
    }
    r.intersecting = best_ == 0;
    return r;
  }

 private:
  void prepare_side(int side, const TriangleMesh& m) {
    const std::size_t need = kArenaPerTriangle * m.num_triangles() + 16;
    if (s_.arena[side].size() < need) s_.arena[side].resize(need);
    s_.top[side] = 0;
    if (s_.stamp[side].size() < m.num_vertices()) s_.stamp[side].resize(m.num_vertices(), 0);
  }

  /// Whether a part whose distance is at least `lb` can be dropped; records the bound where the
  /// mode's answer depends on dropped parts.
  bool prune(double lb) {
    switch (request_.mode) {
      case QueryMode::Exact:
        return lb >= std::min(best_, cutoff_);
      case QueryMode::LowerBound:
        if (lb >= std::min(best_, cutoff_) - eps_) {
          pruned_ = std::min(pruned_, lb);
          return true;
        }
        return false;
      case QueryMode::Bounded:
        if (lb >= request_.threshold) {
          pruned_ = std::min(pruned_, lb);
          return true;
        }
        return lb >= best_;
    }
    return false;
  }

  /// A distance that no pair worth examining reaches (for GJK's early stop and hash inflation).
  double limit() const {
    switch (request_.mode) {
      case QueryMode::Exact:
        return std::min(best_, cutoff_);
      case QueryMode::LowerBound:
        return std::min(best_, cutoff_) - eps_;
      case QueryMode::Bounded:
        return std::min(best_, request_.threshold);
    }
    return kInf;
  }

  void offer(std::uint32_t ta, std::uint32_t tb, const TriangleDistance& d) {
    ++stats_.triangle_tests;
    record(ta, tb, d);
  }

  /// Takes a real pair's distance as the best so far if it is closer.
  void record(std::uint32_t ta, std::uint32_t tb, const TriangleDistance& d) {
    if (d.distance < best_) {
      best_ = d.distance;
      best_p_ = d.p;
      best_q_ = d.q;
      best_ta_ = static_cast<int>(ta);
      best_tb_ = static_cast<int>(tb);
      if (request_.mode == QueryMode::Bounded && best_ < request_.threshold) done_ = true;
    }
  }

  /// GJK's closest real vertex pair, upgraded to the distance of two triangles using those
  /// vertices: a real pair no farther apart, with triangle ids for the result.
  void offer_vertices(const GjkResult& g) {
    if (!(g.upper_bound < best_)) return;
    const int ta = dA_.triangle_of_vertex(g.vertex_a);
    const int tb = dB_.triangle_of_vertex(g.vertex_b);
    TriangleCorners cb = corners(B_, static_cast<std::uint32_t>(tb));
    for (Vec3& v : cb.v) v = X_AB_ * v;
    offer(static_cast<std::uint32_t>(ta), static_cast<std::uint32_t>(tb),
          triangle_distance(corners(A_, static_cast<std::uint32_t>(ta)), cb));
  }

  /// Lower bound from bounding spheres and the six box face axes (each axis gap is a lower bound
  /// on the distance).
  double cheap_bound(const SubMesh& a, const SubMesh& b) const {
    double lb = (X_AB_ * b.center - a.center).norm() - a.radius - b.radius;
    const Vec3 hb = 0.5 * b.box.extent(), ha = 0.5 * a.box.extent();
    const Vec3 cb_A = X_AB_ * b.box.center();
    const Vec3 rb = abs_R_ * hb;
    for (int i = 0; i < 3; ++i)
      lb = std::max(lb,
                    std::max(a.box.min[i] - (cb_A[i] + rb[i]), (cb_A[i] - rb[i]) - a.box.max[i]));
    const Vec3 ca_B = X_BA_ * a.box.center();
    const Vec3 ra = abs_R_.transpose() * ha;
    for (int j = 0; j < 3; ++j)
      lb = std::max(lb,
                    std::max(b.box.min[j] - (ca_B[j] + ra[j]), (ca_B[j] - ra[j]) - b.box.max[j]));
    return std::max(lb, 0.0);
  }

  void visit(const SubMesh& a, const SubMesh& b, double lb, bool root) {
    if (done_ || prune(lb)) return;
    const bool run_gjk = !options_.use_cache || a.nverts + b.nverts <= options_.gjk_max_vertices;
    if (run_gjk) {
      GjkOptions go;
      go.stop_lower_bound = limit();
      if (request_.mode == QueryMode::Bounded) go.stop_upper_bound = request_.threshold;
      // A lower-bound query needs the hull distance only to within its tolerance: GJK's
      // certified gap is what prunes, and it is valid at every iteration.
      if (request_.mode == QueryMode::LowerBound)
        go.absolute_tolerance = std::max(go.absolute_tolerance, kGjkToleranceShare * eps_);
      // A pair too large to hash is split unless GJK prunes it: once the hulls are proven
      // closer than the limit, more iterations could only tighten the upper bound (the triangle
      // tests below the split do that). Bounded queries keep iterating (a vertex pair below the
      // threshold ends them), exact ones too (measured no faster), and the roots, for the
      // warm-start direction they leave.
      const bool hashable = !options_.use_cache || a.ntris + b.ntris <= options_.hash_max_triangles;
      if (!root && !hashable && request_.mode == QueryMode::LowerBound)
        go.give_up_below = go.stop_lower_bound;
      go.initial_direction_A =
          root && initial_dir_.squaredNorm() > 0 ? initial_dir_ : Vec3(X_AB_ * b.center - a.center);
      const ConvexHull* hull_a = a.hull_node ? a.hull_node->hull(A_) : nullptr;
      const ConvexHull* hull_b = b.hull_node ? b.hull_node->hull(B_) : nullptr;
      const GjkResult g =
          gjk_distance({A_.vertices().data(), a.verts, a.nverts, hull_a},
                       {B_.vertices().data(), b.verts, b.nverts, hull_b}, X_AB_, go);
      ++stats_.gjk_calls;
      offer_vertices(g);
      if (root && !g.overlap && g.lower_bound > 0) root_dir_ = g.direction_A;
      if (done_ || prune(g.lower_bound)) return;
      const bool disjoint = !g.overlap && g.lower_bound > 0;
      if (disjoint && (!options_.use_cache || a.ntris + b.ntris <= options_.hash_max_triangles)) {
        hash_stage(a, b, g.direction_A);
        return;
      }
    }
    if (a.ntris <= options_.leaf_triangles && b.ntris <= options_.leaf_triangles) {
      leaf_pairs(a, b);
      return;
    }
    bool split_a;
    if (a.ntris <= options_.leaf_triangles || a.ntris < 2)
      split_a = false;
    else if (b.ntris <= options_.leaf_triangles || b.ntris < 2)
      split_a = true;
    else
      split_a = a.radius >= b.radius;
    ++stats_.splits;
    const int side = split_a ? 0 : 1;
    const std::size_t mark = s_.top[side];
    SubMesh c[2];
    split(side, split_a ? a : b, c);
    double l[2];
    for (int i = 0; i < 2; ++i) l[i] = split_a ? cheap_bound(c[i], b) : cheap_bound(a, c[i]);
    const int first = l[0] <= l[1] ? 0 : 1;
    for (int k = 0; k < 2; ++k) {
      const int i = k == 0 ? first : 1 - first;
      if (split_a)
        visit(c[i], b, l[i], false);
      else
        visit(a, c[i], l[i], false);
    }
    s_.top[side] = mark;
  }

  void split(int side, const SubMesh& parent, SubMesh (&c)[2]) {
    const TriangleMesh& m = side == 0 ? A_ : B_;
    if (parent.node) {
      c[0] = view(*parent.node->child(0, m));
      c[1] = view(*parent.node->child(1, m));
      return;
    }
    // On-the-fly split in the scratch arena (no cache): copy, median-split, collect vertices.
    std::vector<std::uint32_t>& arena = s_.arena[side];
    std::uint32_t* t = arena.data() + s_.top[side];
    std::copy(parent.tris, parent.tris + parent.ntris, t);
    s_.top[side] += parent.ntris;
    median_split(m, t, parent.ntris, longest_axis(parent.box));
    const std::uint32_t half = parent.ntris / 2;
    const std::uint32_t counts[2] = {half, parent.ntris - half};
    const std::uint32_t* starts[2] = {t, t + half};
    std::vector<std::uint32_t>& stamp = s_.stamp[side];
    for (int i = 0; i < 2; ++i) {
      if (++s_.stamp_counter[side] == 0) {
        std::fill(stamp.begin(), stamp.end(), 0);
        s_.stamp_counter[side] = 1;
      }
      const std::uint32_t mark = s_.stamp_counter[side];
      std::uint32_t* v = arena.data() + s_.top[side];
      std::uint32_t nv = 0;
      for (std::uint32_t k = 0; k < counts[i]; ++k)
        for (std::uint32_t vi : m.triangles()[starts[i][k]])
          if (stamp[vi] != mark) {
            stamp[vi] = mark;
            v[nv++] = vi;
          }
      s_.top[side] += nv;
      assert(s_.top[side] <= arena.size());
      c[i].tris = starts[i];
      c[i].ntris = counts[i];
      c[i].verts = v;
      c[i].nverts = nv;
      c[i].node = nullptr;
      c[i].hull_node = nullptr;
      bound_vertices(m, v, nv, c[i].box, c[i].center, c[i].radius);
    }
  }

  void transform_b(const SubMesh& b) {
    const auto& vb = B_.vertices();
    for (std::uint32_t i = 0; i < b.nverts; ++i) s_.xb[b.verts[i]] = X_AB_ * vb[b.verts[i]];
  }

  TriangleCorners corners_b(std::uint32_t t) const {
    const Triangle& tri = B_.triangles()[t];
    return {{s_.xb[tri[0]], s_.xb[tri[1]], s_.xb[tri[2]]}};
  }

  static Aabb box_of(const TriangleCorners& c) {
    Aabb box;
    for (const Vec3& v : c.v) box.extend(v);
    return box;
  }

  void leaf_pairs(const SubMesh& a, const SubMesh& b) {
    transform_b(b);
    for (std::uint32_t i = 0; i < a.ntris && !done_; ++i) {
      const TriangleCorners ta = corners(A_, a.tris[i]);
      const Aabb box_a = box_of(ta);
      for (std::uint32_t j = 0; j < b.ntris && !done_; ++j) {
        const TriangleCorners tb = corners_b(b.tris[j]);
        if (prune(box_a.distance(box_of(tb)))) continue;
        offer(a.tris[i], b.tris[j], triangle_distance(ta, tb));
      }
    }
  }

  /// Stage 2: the hulls are disjoint with unit separating direction n (A towards B). Only
  /// triangles close enough to their hull's support plane survive; survivors meet in a spatial
  /// hash over the plane orthogonal to n.
  void hash_stage(const SubMesh& a, const SubMesh& b, const Vec3& n) {
    ++stats_.hash_stages;
    transform_b(b);
    // Slabs first in small records (sorting them moves 16 bytes, not a whole Survivor), boxes
    // only for the triangles that survive the cull.
    auto& ca = s_.ca;
    auto& cb = s_.cb;
    if (ca.size() < a.ntris) ca.resize(a.ntris);
    if (cb.size() < b.ntris) cb.resize(b.ntris);
    const auto& va = A_.vertices();
    double h_a = -kInf, h_b = kInf;
    for (std::uint32_t i = 0; i < a.ntris; ++i) {
      const Triangle& t = A_.triangles()[a.tris[i]];
      const double m = std::max({n.dot(va[t[0]]), n.dot(va[t[1]]), n.dot(va[t[2]])});
      h_a = std::max(h_a, m);
      ca[i] = {a.tris[i], m};
    }
    for (std::uint32_t j = 0; j < b.ntris; ++j) {
      const Triangle& t = B_.triangles()[b.tris[j]];
      const double m = std::min({n.dot(s_.xb[t[0]]), n.dot(s_.xb[t[1]]), n.dot(s_.xb[t[2]])});
      h_b = std::min(h_b, m);
      cb[j] = {b.tris[j], m};
    }
    // Any pair's distance is at least its projection onto n: gap + slab_a + slab_b.
    const double gap = std::max(0.0, h_b - h_a);
    auto cull = [&](std::vector<SlabEntry>& list, std::uint32_t count, bool is_a) {
      std::size_t k = 0;
      for (std::uint32_t i = 0; i < count; ++i) {
        SlabEntry e = list[i];
        e.slab = is_a ? h_a - e.slab : e.slab - h_b;
        if (!prune(gap + e.slab)) list[k++] = e;
      }
      std::sort(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(k),
                [](const SlabEntry& x, const SlabEntry& y) { return x.slab < y.slab; });
      return k;
    };
    const std::size_t na = cull(ca, a.ntris, true);
    const std::size_t nb = cull(cb, b.ntris, false);
    if (na == 0 || nb == 0) return;
    auto& sa = s_.sa;
    auto& sb = s_.sb;
    sa.resize(na);
    sb.resize(nb);
    for (std::size_t i = 0; i < na; ++i) {
      sa[i].tri = ca[i].tri;
      sa[i].slab = ca[i].slab;
      sa[i].box = box_of(corners(A_, ca[i].tri));
    }
    for (std::size_t j = 0; j < nb; ++j) {
      sb[j].tri = cb[j].tri;
      sb[j].slab = cb[j].slab;
      sb[j].box = box_of(corners_b(cb[j].tri));
    }

    auto try_pair = [&](const Survivor& x, const Survivor& y) {
      if (prune(gap + x.slab + y.slab)) return false;  // sorted: the rest of y's list too
      if (!prune(x.box.distance(y.box)))
        offer(x.tri, y.tri, triangle_distance(corners(A_, x.tri), corners_b(y.tri)));
      return true;
    };

    if (sa.size() * sb.size() <= kSweepMaxPairs) {
      for (const Survivor& x : sa) {
        if (done_ || prune(gap + x.slab)) break;
        for (const Survivor& y : sb)
          if (done_ || !try_pair(x, y)) break;
      }
      return;
    }

    // Hash: A's rectangles inflated by the lateral reach sqrt(limit^2 - gap^2) that a pair
    // closer than the limit can have, B's plain; a pair that can still hold the minimum then
    // shares a cell.
    const Vec3 u = n.unitOrthogonal();
    const Vec3 w = n.cross(u);
    auto project = [&](Survivor& s, const TriangleCorners& c) {
      s.rect = {kInf, kInf, -kInf, -kInf};
      for (const Vec3& v : c.v) {
        const double x = u.dot(v), y = w.dot(v);
        s.rect.x0 = std::min(s.rect.x0, x);
        s.rect.x1 = std::max(s.rect.x1, x);
        s.rect.y0 = std::min(s.rect.y0, y);
        s.rect.y1 = std::max(s.rect.y1, y);
      }
    };
    double mean_extent = 0;
    for (Survivor& s : sa) {
      project(s, corners(A_, s.tri));
      mean_extent += std::max(s.rect.x1 - s.rect.x0, s.rect.y1 - s.rect.y0);
    }
    for (Survivor& s : sb) project(s, corners_b(s.tri));
    mean_extent /= static_cast<double>(sa.size());
    const double L = limit();
    const double reach =
        std::sqrt(std::max(0.0, L * L - gap * gap)) * (1 + kInflateRelative) + kInflateAbsolute;
    const double cell = std::max({mean_extent, reach, kInflateAbsolute});
    s_.hash.reset(cell, sa.size() * 4);
    for (std::uint32_t i = 0; i < sa.size(); ++i) {
      const Rect& r = sa[i].rect;
      s_.hash.add(i, {r.x0 - reach, r.y0 - reach, r.x1 + reach, r.y1 + reach});
    }
    s_.hash.build();
    auto& stamp = s_.candidate_stamp;
    stamp.assign(sa.size(), 0);
    std::uint32_t mark = 0;
    for (const Survivor& y : sb) {
      if (done_ || prune(gap + y.slab)) break;
      ++mark;
      s_.hash.for_each_candidate(y.rect, [&](std::uint32_t i) {
        if (done_ || stamp[i] == mark) return;
        stamp[i] = mark;
        try_pair(sa[i], y);
      });
    }
  }

  const DistanceMesh& dA_;
  const DistanceMesh& dB_;
  const TriangleMesh& A_;
  const TriangleMesh& B_;
  const Isometry3 X_AB_, X_BA_;
  const Eigen::Matrix3d abs_R_;
  const QueryRequest request_;
  const MeshDistanceOptions& options_;
  MeshDistanceScratch::Impl& s_;
  QueryStats& stats_;
  double eps_ = 0;
  double cutoff_ = kInf;
  Vec3 initial_dir_ = Vec3::Zero();
  Vec3 root_dir_ = Vec3::Zero();

  double best_ = kInf;
  Vec3 best_p_ = Vec3::Zero(), best_q_ = Vec3::Zero();
  int best_ta_ = -1, best_tb_ = -1;
  double pruned_ = kInf;
  bool done_ = false;
};

}  // namespace

DistanceResult mesh_distance(const DistanceMesh& a, const Isometry3& X_WA, const DistanceMesh& b,
                             const Isometry3& X_WB, const QueryRequest& request,
                             MeshDistanceScratch& scratch, PairCoherence* coherence,
                             const MeshDistanceOptions& options, QueryStats* stats) {
  assert(!a.mesh().empty() && !b.mesh().empty());
  assert(request.tolerance >= 0);
  QueryStats local;
  QueryStats& st = stats ? *stats : local;
  const Isometry3 X_AB = X_WA.inverse() * X_WB;
  Search search(a, b, X_AB, request, options, scratch.impl(), st);
  search.run(a, b, coherence);
  if (coherence) search.keep(*coherence);
  return search.result(X_WA);
}

DistanceResult mesh_distance_brute_force(const TriangleMesh& a, const Isometry3& X_WA,
                                         const TriangleMesh& b, const Isometry3& X_WB,
                                         bool cross_check) {
  DistanceResult r;
  std::vector<TriangleCorners> tb(b.num_triangles());
  for (std::size_t j = 0; j < b.num_triangles(); ++j) {
    tb[j] = corners(b, static_cast<std::uint32_t>(j));
    for (Vec3& v : tb[j].v) v = X_WB * v;
  }
  for (std::size_t i = 0; i < a.num_triangles(); ++i) {
    TriangleCorners ta = corners(a, static_cast<std::uint32_t>(i));
    for (Vec3& v : ta.v) v = X_WA * v;
    Aabb box_a;
    for (const Vec3& v : ta.v) box_a.extend(v);
    for (std::size_t j = 0; j < tb.size(); ++j) {
      if (!cross_check) {
        // Skipping pairs whose boxes are already farther than the best keeps the minimum exact.
        Aabb box_b;
        for (const Vec3& v : tb[j].v) box_b.extend(v);
        if (box_a.distance(box_b) >= r.distance) continue;
      }
      const TriangleDistance d =
          cross_check ? triangle_distance_brute_force(ta, tb[j]) : triangle_distance(ta, tb[j]);
      if (d.distance < r.distance) {
        r.distance = d.distance;
        r.p_W = d.p;
        r.q_W = d.q;
        r.triangle_a = static_cast<int>(i);
        r.triangle_b = static_cast<int>(j);
        r.has_points = true;
      }
    }
  }
  r.intersecting = r.distance == 0;
  return r;
}

}  // namespace attache::proximity
