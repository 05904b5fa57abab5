#pragma once
// Dense ids for short integer tuples ((predicate, args...), (action, args...)): an open-addressing
// hash table over a flat pool, used by the grounder where millions of look-ups must stay cheap.

#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace attache::symbolic {

class TupleInterner {
 public:
  TupleInterner() { table_.assign(kInitialSize, 0); }

  /// Id of the tuple `data[0..len)`, inserting it if new; second = inserted.
  std::pair<int, bool> intern(const int* data, int len) {
    const std::uint64_t h = hash(data, len);
    std::size_t pos = h & (table_.size() - 1);
    while (table_[pos] != 0) {
      const int id = table_[pos] - 1;
      if (hashes_[id] == static_cast<std::uint32_t>(h) && equal(id, data, len)) return {id, false};
      pos = (pos + 1) & (table_.size() - 1);
    }
    const int id = static_cast<int>(offsets_.size());
    offsets_.push_back(static_cast<int>(pool_.size()));
    lengths_.push_back(len);
    hashes_.push_back(static_cast<std::uint32_t>(h));
    pool_.insert(pool_.end(), data, data + len);
    table_[pos] = id + 1;
    if (offsets_.size() * 4 > table_.size() * 3) grow();
    return {id, true};
  }
  /// Id of the tuple or -1.
  int find(const int* data, int len) const {
    const std::uint64_t h = hash(data, len);
    std::size_t pos = h & (table_.size() - 1);
    while (table_[pos] != 0) {
      const int id = table_[pos] - 1;
      if (hashes_[id] == static_cast<std::uint32_t>(h) && equal(id, data, len)) return id;
      pos = (pos + 1) & (table_.size() - 1);
    }
    return -1;
  }
  const int* tuple(int id) const { return pool_.data() + offsets_[id]; }
  int length(int id) const { return lengths_[id]; }
  int size() const { return static_cast<int>(offsets_.size()); }

 private:
  static constexpr std::size_t kInitialSize = 256;

  static std::uint64_t hash(const int* data, int len) {
    std::uint64_t h = 0xcbf29ce484222325ull ^ static_cast<std::uint64_t>(len);
    for (int i = 0; i < len; ++i) {
      h ^= static_cast<std::uint32_t>(data[i]);
      h *= 0x100000001b3ull;
      h ^= h >> 29;
    }
    return h * 0x9e3779b97f4a7c15ull >> 16 | h << 48;
  }
  bool equal(int id, const int* data, int len) const {
    return lengths_[id] == len &&
           std::memcmp(pool_.data() + offsets_[id], data, sizeof(int) * std::size_t(len)) == 0;
  }
  void grow() {
    std::vector<int> t(table_.size() * 2, 0);
    for (int id = 0; id < size(); ++id) {
      std::size_t pos = hash(tuple(id), lengths_[id]) & (t.size() - 1);
      while (t[pos] != 0) pos = (pos + 1) & (t.size() - 1);
      t[pos] = id + 1;
    }
    table_.swap(t);
  }

  std::vector<int> pool_;
  std::vector<int> offsets_;
  std::vector<int> lengths_;
  std::vector<std::uint32_t> hashes_;
  std::vector<int> table_;
};

}  // namespace attache::symbolic
