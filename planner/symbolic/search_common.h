#pragma once
// Search limits, cancellation, progress reporting and statistics shared by every search engine.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

namespace attache::symbolic {

/// Cooperative cancellation: another thread calls cancel(); the search polls cancelled() between
/// expansions and stops with SearchStatus::Cancelled. Thread-safe.
class CancellationToken {
 public:
  void cancel() { flag_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return flag_.load(std::memory_order_relaxed); }
  void reset() { flag_.store(false, std::memory_order_relaxed); }

 private:
  std::atomic<bool> flag_{false};
};

/// A snapshot handed to the progress callback.
struct SearchProgress {
  std::int64_t expanded = 0;
  std::int64_t generated = 0;
  std::int64_t evaluated = 0;
  double best_h = 0.0;  ///< lowest heuristic value seen so far
  double elapsed_seconds = 0.0;
};

struct SearchLimits {
  double time_limit_seconds = 0.0;  ///< <= 0: none
  std::int64_t node_limit = 0;      ///< max expansions; <= 0: none
  /// Stop with NodeLimit after this many expansions in a row without a better best value of the
  /// first heuristic (a search that stopped making progress); <= 0: none.
  std::int64_t stall_limit = 0;
  /// Polled between expansions; may be null. Not owned.
  const CancellationToken* cancel = nullptr;
  /// Called from the searching thread about every `progress_interval_seconds` and whenever the
  /// best heuristic value improves. Must not throw.
  std::function<void(const SearchProgress&)> progress;
  double progress_interval_seconds = 1.0;
};

enum class SearchStatus {
  Solved,
  Unsolvable,  ///< the reachable state space was exhausted without a goal state
  TimedOut,
  NodeLimit,
  Cancelled,
};

const char* to_string(SearchStatus s);

struct SearchStatistics {
  std::int64_t expanded = 0;
  std::int64_t generated = 0;  ///< successors produced (lazy: inserted into the open list)
  std::int64_t evaluated = 0;  ///< states evaluated by the heuristic(s)
  std::int64_t heuristic_calls = 0;
  std::int64_t dead_ends = 0;
  std::int64_t reopened = 0;
  std::int64_t registered_states = 0;
  std::int64_t rejected_by_conditions = 0;  ///< runtime (numeric/module) conditions that failed
  std::int64_t restarts = 0;
  /// Lazy GBFS: heuristics whose queues were dropped because of many dead ends.
  std::int64_t retired_heuristics = 0;
  /// Eager GBFS with defer_non_preferred: successors queued under their parent's values, to be
  /// evaluated only if popped (the portfolio's plateau restart).
  std::int64_t deferred = 0;
  /// States reached by a relaxed-plan lookahead (EagerSearchOptions::lookahead), and the
  /// operators those lookaheads applied.
  std::int64_t lookahead_states = 0;
  std::int64_t lookahead_steps = 0;
  double initial_h = 0.0;
  double search_seconds = 0.0;
};

}  // namespace attache::symbolic
