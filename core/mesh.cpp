#include "core/mesh.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <unordered_map>

namespace attache {

Aabb Aabb::transformed(const Isometry3& X) const {
  Aabb out;
  if (empty()) return out;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(),
                      (i & 4) ? max.z() : min.z());
    out.extend(X * corner);
  }
  return out;
}

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices, std::vector<Triangle> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
#ifndef NDEBUG
  for (const Triangle& t : triangles_)
    for (std::uint32_t i : t) assert(i < vertices_.size());
#endif
}

Aabb TriangleMesh::aabb() const {
  Aabb box;
  for (const Vec3& v : vertices_) box.extend(v);
  return box;
}

TriangleMesh TriangleMesh::transformed(const Isometry3& X_NM) const {
  TriangleMesh out = *this;
  for (Vec3& v : out.vertices_) v = X_NM * v;
  return out;
}

void TriangleMesh::append(const TriangleMesh& other, const Isometry3& X_MB) {
  const auto offset = static_cast<std::uint32_t>(vertices_.size());
  vertices_.reserve(vertices_.size() + other.vertices_.size());
  for (const Vec3& v : other.vertices_) vertices_.push_back(X_MB * v);
  triangles_.reserve(triangles_.size() + other.triangles_.size());
  for (const Triangle& t : other.triangles_)
    triangles_.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

void TriangleMesh::scale(const Vec3& s) {
  for (Vec3& v : vertices_) v = v.cwiseProduct(s);
}

bool TriangleMesh::is_closed() const {
  if (triangles_.empty()) return false;
  std::unordered_map<std::uint64_t, int> edge_count;
  edge_count.reserve(triangles_.size() * 3);
  for (const Triangle& t : triangles_) {
    for (int k = 0; k < 3; ++k) {
      std::uint64_t a = t[k], b = t[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      ++edge_count[(a << 32) | b];
    }
  }
  for (const auto& [edge, count] : edge_count)
    if (count != 2) return false;
  return true;
}

std::size_t TriangleMesh::merge_vertices(double tolerance) {
  if (vertices_.empty()) return 0;
  // Snap to a grid of cell `tolerance` and look at the 27 neighbouring cells, so points closer
  // than the tolerance always meet even when they straddle a cell boundary.
  const double cell = tolerance > 0 ? tolerance : 1e-12;
  // Cell indices are clamped before the cast and hashed in unsigned arithmetic: a far-away
  // vertex (found by fuzz_mesh: 1e14 m at cell 1e-9) overflowed int64, which is undefined.
  constexpr double kMaxCellIndex = 4.0e18;
  auto cell_of = [cell, kMaxCellIndex](double v, int d) {
    const double c = std::clamp(std::floor(v / cell), -kMaxCellIndex, kMaxCellIndex);
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(c)) +
           static_cast<std::uint64_t>(static_cast<std::int64_t>(d));
  };
  auto key_of = [&cell_of](const Vec3& p, int dx, int dy, int dz) {
    return cell_of(p.x(), dx) * 73856093u ^ cell_of(p.y(), dy) * 19349663u ^
           cell_of(p.z(), dz) * 83492791u;
  };
  std::unordered_multimap<std::uint64_t, std::uint32_t> grid;
  grid.reserve(vertices_.size());
  std::vector<Vec3> merged;
  std::vector<std::uint32_t> remap(vertices_.size());
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const Vec3& p = vertices_[i];
    std::int64_t found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto range = grid.equal_range(key_of(p, dx, dy, dz));
          for (auto it = range.first; it != range.second; ++it)
            if ((merged[it->second] - p).norm() <= tolerance) {
              found = it->second;
              break;
            }
        }
    if (found < 0) {
      found = static_cast<std::int64_t>(merged.size());
      merged.push_back(p);
      grid.emplace(key_of(p, 0, 0, 0), static_cast<std::uint32_t>(found));
    }
    remap[i] = static_cast<std::uint32_t>(found);
  }
  const std::size_t removed = vertices_.size() - merged.size();
  vertices_ = std::move(merged);
  for (Triangle& t : triangles_)
    for (std::uint32_t& i : t) i = remap[i];
  return removed;
}

std::size_t TriangleMesh::remove_degenerate_triangles(double area_tolerance) {
  const std::size_t before = triangles_.size();
  std::vector<Triangle> kept;
  kept.reserve(before);
  for (const Triangle& t : triangles_) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    const double area =
        0.5 * (vertices_[t[1]] - vertices_[t[0]]).cross(vertices_[t[2]] - vertices_[t[0]]).norm();
    if (area <= area_tolerance) continue;
    kept.push_back(t);
  }
  triangles_ = std::move(kept);
  return before - triangles_.size();
}

double TriangleMesh::signed_volume() const {
  double six_v = 0;
  for (const Triangle& t : triangles_)
    six_v += vertices_[t[0]].dot(vertices_[t[1]].cross(vertices_[t[2]]));
  return six_v / 6.0;
}

double TriangleMesh::surface_area() const {
  double a = 0;
  for (const Triangle& t : triangles_)
    a += 0.5 * (vertices_[t[1]] - vertices_[t[0]]).cross(vertices_[t[2]] - vertices_[t[0]]).norm();
  return a;
}

}  // namespace attache
