#pragma once
// Open lists for best-first search: FIFO buckets ordered by (key, tie-breaker), and the
// alternation of several such lists with Fast Downward's preferred-operator boosting.

#include <cassert>
#include <deque>
#include <map>
#include <utility>
#include <vector>

namespace attache::symbolic {

/// Ordered by `Key` (lexicographic pair: primary value, tie-breaker); FIFO within equal keys,
/// which keeps the search deterministic and breadth-like on plateaus.
template <class Entry>
class BucketOpenList {
 public:
  using Key = std::pair<double, double>;

  BucketOpenList() = default;
  // The cached `last_` must not follow a copy or move: a std::map's end() lives in the map object,
  // so after the vector of sub-lists in AlternationOpenList grew, a moved list's cache pointed into
  // the freed old list (heap-use-after-free found by ASan; garbage bucket choice without it).
  BucketOpenList(const BucketOpenList& o) : buckets_(o.buckets_), size_(o.size_) {}
  BucketOpenList(BucketOpenList&& o) noexcept : buckets_(std::move(o.buckets_)), size_(o.size_) {
    o.clear();
  }
  BucketOpenList& operator=(const BucketOpenList& o) {
    buckets_ = o.buckets_;
    last_ = buckets_.end();
    size_ = o.size_;
    return *this;
  }
  BucketOpenList& operator=(BucketOpenList&& o) noexcept {
    buckets_ = std::move(o.buckets_);
    last_ = buckets_.end();
    size_ = o.size_;
    o.clear();
    return *this;
  }

  void push(const Key& key, const Entry& e) {
    if (last_ == buckets_.end() || last_->first != key) last_ = buckets_.try_emplace(key).first;
    last_->second.push_back(e);
    ++size_;
  }
  /// Precondition: !empty().
  Entry pop() {
    assert(size_ > 0);
    auto it = buckets_.begin();
    Entry e = it->second.front();
    it->second.pop_front();
    if (it->second.empty()) {
      if (last_ == it) last_ = buckets_.end();
      buckets_.erase(it);
    }
    --size_;
    return e;
  }
  const Key& min_key() const { return buckets_.begin()->first; }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  void clear() {
    buckets_.clear();
    last_ = buckets_.end();
    size_ = 0;
  }

 private:
  std::map<Key, std::deque<Entry>> buckets_;
  typename std::map<Key, std::deque<Entry>>::iterator last_ = buckets_.end();
  std::size_t size_ = 0;
};

/// Round-robin over sub-lists by priority counters; boost() makes the preferred-only sub-lists
/// win the next `amount` picks (Fast Downward's AlternationOpenList).
template <class Entry>
class AlternationOpenList {
 public:
  using Key = typename BucketOpenList<Entry>::Key;

  /// Adds a sub-list; returns its index.
  int add_list(bool preferred_only) {
    lists_.emplace_back();
    preferred_only_.push_back(preferred_only);
    priorities_.push_back(0);
    return static_cast<int>(lists_.size()) - 1;
  }
  void push(int list, const Key& key, const Entry& e) { lists_[list].push(key, e); }
  /// Empties a sub-list for good: pop() never picks an empty list, and the caller stops pushing.
  void retire(int list) { lists_[list].clear(); }
  bool preferred_only(int list) const { return preferred_only_[list]; }
  int num_lists() const { return static_cast<int>(lists_.size()); }

  bool empty() const {
    for (const auto& l : lists_) {
      if (!l.empty()) return false;
    }
    return true;
  }
  std::size_t size() const {
    std::size_t n = 0;
    for (const auto& l : lists_) n += l.size();
    return n;
  }
  /// Precondition: !empty().
  Entry pop() {
    int best = -1;
    for (int i = 0; i < num_lists(); ++i) {
      if (!lists_[i].empty() && (best < 0 || priorities_[i] < priorities_[best])) best = i;
    }
    assert(best >= 0);
    ++priorities_[best];
    return lists_[best].pop();
  }
  void boost(int amount) {
    for (int i = 0; i < num_lists(); ++i) {
      if (preferred_only_[i]) priorities_[i] -= amount;
    }
  }
  void clear() {
    for (auto& l : lists_) l.clear();
    for (auto& p : priorities_) p = 0;
  }

 private:
  std::vector<BucketOpenList<Entry>> lists_;
  std::vector<bool> preferred_only_;
  std::vector<long long> priorities_;
};

}  // namespace attache::symbolic
