#pragma once
// Eager best-first search: successors are evaluated when generated. Greedy (rank by h) or
// weighted A* (rank by g + w·h, ties by h, reopening closed states on cheaper paths), optionally
// with preferred-operator open lists like Fast Downward's eager_greedy / eager_wastar.

#include <vector>

#include "planner/symbolic/heuristic.h"
#include "planner/symbolic/novelty_table.h"
#include "planner/symbolic/open_list.h"
#include "planner/symbolic/search_engine.h"

namespace attache::symbolic {

struct EagerSearchOptions {
  std::vector<Heuristic*> heuristics;  ///< not owned; several are alternated
  bool preferred_operators = true;
  int boost = 0;         ///< Fast Downward's eager default
  double weight = -1.0;  ///< < 0: greedy; otherwise weighted A* with this weight
  /// Greedy only: one more open list, ranked by (novelty, h) of the first heuristic — novelty 1
  /// when the state makes an atom true that no earlier state with the same h had (Lipovetzky &
  /// Geffner's h-partitioned width-1 novelty, BFWS), 2 otherwise. Alternated with the others,
  /// it keeps exploring states that differ from what the plateau has seen, where FF's own lists
  /// expand the same plateau breadth-first.
  bool novelty_list = false;
};

class EagerSearch final : public SearchEngine {
 public:
  EagerSearch(const GroundTask& task, const SuccessorGenerator& generator, ModuleOracle* modules,
              const SearchLimits& limits, EagerSearchOptions options);

 private:
  struct Entry {
    StateId id;
    double g;  ///< g at insertion: stale entries (a cheaper path arrived later) are skipped
  };

  SearchStatus search() override;
  bool evaluate(StateId id, const StateView& state, std::vector<OperatorId>* preferred);
  void push(StateId id, bool preferred);

  EagerSearchOptions options_;
  bool greedy_;
  AlternationOpenList<Entry> open_;
  std::vector<int> regular_list_;
  std::vector<int> preferred_list_;
  std::vector<double> h_;  ///< num_heuristics values per registered state
  std::vector<double> best_;
  std::vector<OperatorId> preferred_;
  std::vector<std::uint32_t> preferred_mark_;
  std::uint32_t mark_epoch_ = 0;
  std::vector<OperatorId> ops_;
  int novelty_list_ = -1;
  NoveltyTable novelty_;
};

}  // namespace attache::symbolic
