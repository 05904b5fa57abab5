#include "proximity/spatial_hash.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace attache::proximity {
namespace {

// Teschner et al.'s three large primes.
constexpr std::uint64_t kPrimeX = 73856093u;
constexpr std::uint64_t kPrimeY = 19349663u;
constexpr std::uint64_t kPrimeZ = 83492791u;

// Primes just above powers of two: table sizes from 2^4 to 2^27.
constexpr std::uint64_t kTablePrimes[] = {
    17,      37,      67,      131,     257,      521,      1031,     2053,
    4099,    8209,    16411,   32771,   65537,    131101,   262147,   524309,
    1048583, 2097169, 4194319, 8388617, 16777259, 33554467, 67108879, 134217757};

}  // namespace

std::uint64_t teschner_hash(std::int64_t x, std::int64_t y, std::int64_t z,
                            std::uint64_t table_size) {
  const std::uint64_t h = (static_cast<std::uint64_t>(x) * kPrimeX) ^
                          (static_cast<std::uint64_t>(y) * kPrimeY) ^
                          (static_cast<std::uint64_t>(z) * kPrimeZ);
  return h % table_size;
}

std::uint64_t hash_table_size(std::uint64_t n) {
  for (std::uint64_t p : kTablePrimes)
    if (p >= n) return p;
  return kTablePrimes[std::size(kTablePrimes) - 1];
}

std::int64_t SpatialHash2D::cell_coord(double x) const {
  return static_cast<std::int64_t>(std::floor(x * inv_cell_));
}

void SpatialHash2D::reset(double cell, std::size_t expected_entries) {
  assert(cell > 0);
  inv_cell_ = 1.0 / cell;
  size_ = hash_table_size(2 * expected_entries + 1);
  entry_bucket_.clear();
  entry_id_.clear();
}

std::uint64_t SpatialHash2D::cells_of(const Rect& r) const {
  return static_cast<std::uint64_t>(cell_coord(r.x1) - cell_coord(r.x0) + 1) *
         static_cast<std::uint64_t>(cell_coord(r.y1) - cell_coord(r.y0) + 1);
}

void SpatialHash2D::add(std::uint32_t id, const Rect& r) {
  const std::int64_t x0 = cell_coord(r.x0), x1 = cell_coord(r.x1);
  const std::int64_t y0 = cell_coord(r.y0), y1 = cell_coord(r.y1);
  for (std::int64_t x = x0; x <= x1; ++x)
    for (std::int64_t y = y0; y <= y1; ++y) {
      entry_bucket_.push_back(teschner_hash(x, y, 0, size_));
      entry_id_.push_back(id);
    }
}

void SpatialHash2D::build() {
  bucket_start_.assign(size_ + 1, 0);
  for (std::uint64_t b : entry_bucket_) ++bucket_start_[b + 1];
  for (std::uint64_t b = 0; b < size_; ++b) bucket_start_[b + 1] += bucket_start_[b];
  sorted_id_.resize(entry_id_.size());
  // Stable fill: each bucket keeps insertion order (the caller adds items best-first).
  std::vector<std::uint32_t>& pos = fill_;
  pos.assign(bucket_start_.begin(), bucket_start_.end() - 1);
  for (std::size_t k = 0; k < entry_id_.size(); ++k)
    sorted_id_[pos[entry_bucket_[k]]++] = entry_id_[k];
}

}  // namespace attache::proximity
