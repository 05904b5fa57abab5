#pragma once
// Width-1 novelty partitioned by heuristic value (Lipovetzky & Geffner, "Best-First Width
// Search", AAAI 2017): a state is novel (1) when it makes an atom true that no state recorded
// before with the same heuristic value had, otherwise not (2). Used as an extra open list that
// ranks by (novelty, h), so the search keeps trying states unlike those its plateau has seen.

#include <unordered_map>
#include <vector>

#include "planner/symbolic/state.h"

namespace attache::symbolic {

class NoveltyTable {
 public:
  static constexpr int kNovel = 1;
  static constexpr int kNotNovel = 2;

  /// kNovel or kNotNovel for `state` among the states recorded with value `h`; records the
  /// state's atoms under `h`. Not thread-safe.
  int novelty(const StateView& state, double h);
  /// True when `atom` is in no state recorded with value `h`.
  bool unseen(double h, AtomId atom) const {
    const auto it = seen_.find(h);
    return it == seen_.end() || !((it->second[atom >> 6] >> (atom & 63)) & 1u);
  }
  void clear() { seen_.clear(); }

 private:
  /// Per heuristic value: atoms true in some recorded state (bitset words of the state layout).
  std::unordered_map<double, std::vector<Word>> seen_;
};

}  // namespace attache::symbolic
