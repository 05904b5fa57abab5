#pragma once
// Duplicate detection: every distinct packed state gets a dense StateId. States live in fixed-size
// segments (no reallocation copies, so peak memory stays close to the payload) and an open-
// addressing hash table of ids finds duplicates.

#include <cstdint>
#include <memory>
#include <vector>

#include "planner/symbolic/state.h"

namespace attache::symbolic {

using StateId = std::int32_t;
constexpr StateId kNoState = -1;

class StateRegistry {
 public:
  explicit StateRegistry(const StateLayout& layout);

  /// Returns the id of `state` (words of the registry's layout) and whether it was new. The words
  /// are copied; the caller keeps ownership of `state`.
  std::pair<StateId, bool> insert(const Word* state);
  /// The packed words of a registered state; valid for the registry's lifetime.
  const Word* get(StateId id) const {
    return segments_[id >> kSegmentShift].get() + std::size_t(id & kSegmentMask) * words_;
  }
  StateView view(StateId id) const { return StateView(get(id), &layout_); }
  int size() const { return size_; }
  const StateLayout& layout() const { return layout_; }
  /// Approximate heap bytes owned (states + hash table).
  std::size_t memory_bytes() const;

 private:
  static constexpr int kSegmentShift = 14;  // 16384 states per segment
  static constexpr int kSegmentMask = (1 << kSegmentShift) - 1;

  std::uint64_t hash(const Word* s) const;
  bool equal(const Word* a, const Word* b) const;
  void grow_table();

  StateLayout layout_;
  int words_;
  int size_ = 0;
  std::vector<std::unique_ptr<Word[]>> segments_;
  /// Slot = (hash high 32 bits << 32) | (id + 1); 0 marks an empty slot.
  std::vector<std::uint64_t> table_;
  std::uint64_t mask_ = 0;
};

}  // namespace attache::symbolic
