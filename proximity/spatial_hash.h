#pragma once
// Spatial hashing (Teschner et al., "Optimized spatial hashing for collision detection of
// deformable objects", VMV 2003): integer cell coordinates hashed by
//   h = ((x * 73856093) xor (y * 19349663) xor (z * 83492791)) mod n
// in unsigned 64-bit arithmetic (wrap-around is defined; negative cells are fine), n prime.
// Used by the mesh distance algorithm (paper §IV, stage 2) on a 2-D grid in the plane orthogonal
// to the separating direction (z = 0), where lateral overlap is the only thing left to test.
//
// Not thread-safe: one instance per thread (it is per-query scratch). Reuses its memory.

#include <cstdint>
#include <vector>

namespace attache::proximity {

/// Teschner's hash of cell (x, y, z) into [0, table_size).
std::uint64_t teschner_hash(std::int64_t x, std::int64_t y, std::int64_t z,
                            std::uint64_t table_size);

/// A prime >= n from a fixed table (the hash's table sizes).
std::uint64_t hash_table_size(std::uint64_t n);

/// 2-D rectangle [x0, x1] x [y0, y1].
struct Rect {
  double x0, y0, x1, y1;
};

class SpatialHash2D {
 public:
  /// Starts a new table with square cells of edge `cell` (> 0) for about `expected_entries`.
  void reset(double cell, std::size_t expected_entries);
  /// Adds item `id` to every cell its rectangle touches. Call add() for all items, then build().
  void add(std::uint32_t id, const Rect& r);
  /// Finalises the buckets (counting sort); no add() afterwards until reset().
  void build();
  /// Calls f(id) for every item sharing a bucket with a cell of `r` (hash collisions included,
  /// so the caller must test candidates; duplicates across cells are possible).
  template <class F>
  void for_each_candidate(const Rect& r, F&& f) const;
  /// Cells the rectangle touches (for the caller's cost model).
  std::uint64_t cells_of(const Rect& r) const;

 private:
  std::int64_t cell_coord(double x) const;
  double inv_cell_ = 1;
  std::uint64_t size_ = 1;
  std::vector<std::uint64_t> entry_bucket_;
  std::vector<std::uint32_t> entry_id_;
  std::vector<std::uint32_t> bucket_start_;
  std::vector<std::uint32_t> sorted_id_;
  std::vector<std::uint32_t> fill_;
};

template <class F>
void SpatialHash2D::for_each_candidate(const Rect& r, F&& f) const {
  const std::int64_t x0 = cell_coord(r.x0), x1 = cell_coord(r.x1);
  const std::int64_t y0 = cell_coord(r.y0), y1 = cell_coord(r.y1);
  for (std::int64_t x = x0; x <= x1; ++x)
    for (std::int64_t y = y0; y <= y1; ++y) {
      const std::uint64_t b = teschner_hash(x, y, 0, size_);
      for (std::uint32_t k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) f(sorted_id_[k]);
    }
}

}  // namespace attache::proximity
