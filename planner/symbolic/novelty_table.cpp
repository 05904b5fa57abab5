#include "planner/symbolic/novelty_table.h"

namespace attache::symbolic {

int NoveltyTable::novelty(const StateView& state, double h) {
  const int words = state.layout().atom_words;
  std::vector<Word>& seen = seen_[h];
  if (seen.empty()) seen.assign(static_cast<std::size_t>(words), 0);
  bool novel = false;
  for (int w = 0; w < words; ++w) {
    const Word fresh = state.data()[w] & ~seen[w];
    if (fresh != 0) {
      novel = true;
      seen[w] |= fresh;
    }
  }
  return novel ? kNovel : kNotNovel;
}

}  // namespace attache::symbolic
