#pragma once
// Packed states: the atom bitset followed by the numeric state fluents, all in 64-bit words, so a
// state is one contiguous block that hashes and compares with memcmp-like loops.

#include <cstdint>
#include <cstring>
#include <vector>

#include "planner/symbolic/task.h"

namespace attache::symbolic {

using Word = std::uint64_t;
constexpr int kBitsPerWord = 64;

/// Layout of a packed state for one task.
struct StateLayout {
  int num_atoms = 0;
  int num_fluents = 0;
  int atom_words = 0;  ///< words holding the bitset
  int words = 0;       ///< atom_words + num_fluents

  explicit StateLayout(const GroundTask& task)
      : num_atoms(task.num_atoms()),
        num_fluents(task.num_fluents()),
        atom_words((task.num_atoms() + kBitsPerWord - 1) / kBitsPerWord),
        words(atom_words + task.num_fluents()) {}
  StateLayout() = default;
};

/// Read-only view of a packed state. Does not own the words; valid while they are.
class StateView {
 public:
  StateView() = default;
  StateView(const Word* data, const StateLayout* layout) : data_(data), layout_(layout) {}

  bool atom(AtomId a) const { return (data_[a >> 6] >> (a & 63)) & 1u; }
  double value(FluentId f) const {
    double v;
    std::memcpy(&v, data_ + layout_->atom_words + f, sizeof v);
    return v;
  }
  const Word* data() const { return data_; }
  const StateLayout& layout() const { return *layout_; }

 private:
  const Word* data_ = nullptr;
  const StateLayout* layout_ = nullptr;
};

/// A mutable packed state (successor construction, initial state).
class StateBuffer {
 public:
  explicit StateBuffer(const StateLayout* layout) : layout_(layout), words_(layout->words, 0) {}

  void assign(const Word* src) { std::memcpy(words_.data(), src, words_.size() * sizeof(Word)); }
  void set_atom(AtomId a) { words_[a >> 6] |= Word{1} << (a & 63); }
  void clear_atom(AtomId a) { words_[a >> 6] &= ~(Word{1} << (a & 63)); }
  bool atom(AtomId a) const { return (words_[a >> 6] >> (a & 63)) & 1u; }
  void set_value(FluentId f, double v) {
    // One canonical bit pattern per number so equal states hash and compare equal.
    if (v == 0.0) v = 0.0;
    std::memcpy(&words_[layout_->atom_words + f], &v, sizeof v);
  }
  double value(FluentId f) const {
    double v;
    std::memcpy(&v, &words_[layout_->atom_words + f], sizeof v);
    return v;
  }
  StateView view() const { return StateView(words_.data(), layout_); }
  const Word* data() const { return words_.data(); }
  Word* data() { return words_.data(); }

 private:
  const StateLayout* layout_;
  std::vector<Word> words_;
};

/// Builds the packed initial state of a task.
inline StateBuffer make_initial_state(const GroundTask& task, const StateLayout* layout) {
  StateBuffer s(layout);
  for (AtomId a : task.init_atoms) s.set_atom(a);
  for (FluentId f = 0; f < task.num_fluents(); ++f) s.set_value(f, task.init_values[f]);
  return s;
}

}  // namespace attache::symbolic
