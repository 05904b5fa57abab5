#include "planner/symbolic/state_registry.h"

#include <cassert>
#include <cstring>

namespace attache::symbolic {

namespace {

constexpr std::size_t kInitialTableSize = 1024;
// Grow when more than 3/4 of the slots are used: linear probing stays short.
constexpr int kMaxLoadNumerator = 3;
constexpr int kMaxLoadDenominator = 4;

inline std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ull;
  x ^= x >> 33;
  return x;
}

}  // namespace

StateRegistry::StateRegistry(const StateLayout& layout)
    : layout_(layout), words_(layout.words > 0 ? layout.words : 1) {
  table_.assign(kInitialTableSize, 0);
  mask_ = kInitialTableSize - 1;
}

std::uint64_t StateRegistry::hash(const Word* s) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < layout_.words; ++i) h = mix64(h ^ s[i]) + 0x9e3779b97f4a7c15ull * (i + 1);
  return mix64(h);
}

bool StateRegistry::equal(const Word* a, const Word* b) const {
  return std::memcmp(a, b, sizeof(Word) * layout_.words) == 0;
}

void StateRegistry::grow_table() {
  std::vector<std::uint64_t> old;
  old.swap(table_);
  table_.assign(old.size() * 2, 0);
  mask_ = table_.size() - 1;
  for (std::uint64_t slot : old) {
    if (slot == 0) continue;
    const StateId id = static_cast<StateId>((slot & 0xffffffffu) - 1);
    std::uint64_t pos = hash(get(id)) & mask_;
    while (table_[pos] != 0) pos = (pos + 1) & mask_;
    table_[pos] = slot;
  }
}

std::pair<StateId, bool> StateRegistry::insert(const Word* state) {
  const std::uint64_t h = hash(state);
  const std::uint64_t tag = h >> 32;
  std::uint64_t pos = h & mask_;
  while (true) {
    const std::uint64_t slot = table_[pos];
    if (slot == 0) break;
    if ((slot >> 32) == tag) {
      const StateId id = static_cast<StateId>((slot & 0xffffffffu) - 1);
      if (equal(get(id), state)) return {id, false};
    }
    pos = (pos + 1) & mask_;
  }
  const StateId id = size_++;
  if ((id >> kSegmentShift) >= static_cast<int>(segments_.size())) {
    segments_.push_back(std::make_unique<Word[]>(std::size_t(kSegmentMask + 1) * words_));
  }
  Word* dst = segments_[id >> kSegmentShift].get() + std::size_t(id & kSegmentMask) * words_;
  if (layout_.words > 0) std::memcpy(dst, state, sizeof(Word) * layout_.words);
  table_[pos] = (tag << 32) | static_cast<std::uint64_t>(id + 1);
  if (std::uint64_t(size_) * kMaxLoadDenominator > table_.size() * kMaxLoadNumerator) grow_table();
  return {id, true};
}

std::size_t StateRegistry::memory_bytes() const {
  return segments_.size() * std::size_t(kSegmentMask + 1) * words_ * sizeof(Word) +
         table_.size() * sizeof(std::uint64_t);
}

}  // namespace attache::symbolic
