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
  /// Greedy with preferred operators only: successors reached by a non-preferred operator are
  /// queued under their parent's values and evaluated when popped (then expanded), as in lazy
  /// search; preferred successors are evaluated before queueing as usual.
  bool defer_non_preferred = false;
  /// With defer_non_preferred: preferred successors are queued unevaluated too (in the
  /// preferred lists, under their parent's values), so every state is evaluated only when it is
  /// popped — lazy search's one evaluation per expansion, with duplicates detected and novelty
  /// ranked on the generated states.
  bool defer_preferred = false;
  /// Greedy only: after a state is evaluated, apply the operators of the first heuristic's
  /// relaxed plan, cheapest first, as long as one is applicable (its runtime and module
  /// conditions checked as in any expansion; one that fails is dropped), and queue the state
  /// reached after at least kMinLookaheadSteps of them, evaluated, as a preferred successor —
  /// YAHSP's lookahead (Vidal 2004) without its plan repair. A lookahead state with a lower
  /// estimate than its origin looks ahead again (up to kMaxLookaheadChain states). Where FF
  /// rises at a load or drive because its relaxed plan had chosen another vehicle for it, the
  /// lookahead carries that relaxed plan out at once instead of searching the plateau behind the
  /// step (transport p29, p30).
  bool lookahead = false;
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
  /// Evaluates every heuristic on `state` (stored in h_) and, with preferred operators on,
  /// records its preferred operators; false for a dead end.
  bool evaluate(StateId id, const StateView& state);
  void push(StateId id, bool preferred);
  /// Evaluates the new state `id` and queues it (Open) or marks it a dead end; false for a dead
  /// end.
  bool evaluate_and_queue(StateId id, bool preferred);
  /// Records the best h values reached (progress for the search engine's reports) and, when the
  /// state improves one of them, boosts the preferred lists by options_.boost.
  void note_progress(StateId id);
  /// Relaxed-plan lookahead from the evaluated state `id` (options_.lookahead). Polls
  /// limit_reached() before every operator it applies; true (with `why` set) when a limit or the
  /// cancellation stopped it, and the search then stops with `why`.
  bool lookahead_from(StateId id, SearchStatus* why);
  /// Whether operator `o` (lookahead_plan_[self]) deletes, for good, a propositional
  /// precondition of another of the lookahead's applicable candidates_.
  bool deletes_precondition_of_others(OperatorId o, std::size_t self) const;

  EagerSearchOptions options_;
  bool greedy_;
  AlternationOpenList<Entry> open_;
  std::vector<int> regular_list_;
  std::vector<int> preferred_list_;
  std::vector<double> h_;  ///< num_heuristics values per registered state
  std::vector<double> best_;
  /// Preferred operators of every evaluated state, collected when it is evaluated (flat pool,
  /// one [begin, end) range per state id): expanding a state then needs no second heuristic
  /// call, which cost one FF evaluation per expansion on top of ~6 for its successors.
  std::vector<OperatorId> preferred_pool_;
  std::vector<std::size_t> preferred_begin_;
  std::vector<std::uint32_t> preferred_count_;
  std::vector<std::uint32_t> preferred_mark_;
  std::vector<char> deferred_;  ///< per state id: queued under its parent's values
  std::uint32_t mark_epoch_ = 0;
  std::vector<OperatorId> ops_;
  int novelty_list_ = -1;
  NoveltyTable novelty_;
  std::vector<RelaxedPlanStep> lookahead_plan_;  ///< scratch of lookahead_from()
  std::vector<std::size_t> candidates_;          ///< lookahead_plan_ indices applicable now
  StateBuffer lookahead_state_;
};

}  // namespace attache::symbolic
